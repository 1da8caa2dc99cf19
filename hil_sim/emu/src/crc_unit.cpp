#include "crc_unit.hpp"

namespace sf::emu {

namespace {
constexpr uint32_t kCrReset = 1u << 0, kCrRevOut = 1u << 7;

uint32_t reverse_bits(uint32_t v, unsigned bits) {
  uint32_t r = 0;
  for (unsigned i = 0; i < bits; ++i) r |= ((v >> i) & 1u) << (bits - 1 - i);
  return r;
}

uint32_t mask_of(unsigned bits) { return bits >= 32 ? 0xFFFFFFFFu : (1u << bits) - 1u; }
}  // namespace

void CrcUnit::reset() {
  crc_ = 0xFFFFFFFFu;
  idr_ = cr_ = 0;
  init_ = 0xFFFFFFFFu;
  pol_ = 0x04C11DB7u;
  busy_until_ = 0;
}

unsigned CrcUnit::poly_bits() const {
  switch ((cr_ >> 3) & 3u) {
    case 0: return 32;
    case 1: return 16;
    case 2: return 8;
    default: return 7;
  }
}

void CrcUnit::wait_done() {
  if (clock_.cycles < busy_until_) clock_.cycles = busy_until_;
}

void CrcUnit::feed(uint32_t data, unsigned bits) {
  switch ((cr_ >> 5) & 3u) {  // REV_IN
    case 1:                   // bit reversal by byte
      for (unsigned b = 0; b < bits; b += 8) {
        data = (data & ~(0xFFu << b)) | (reverse_bits((data >> b) & 0xFFu, 8) << b);
      }
      break;
    case 2:  // by half-word (a byte access is reversed as a byte)
      if (bits == 8) {
        data = reverse_bits(data, 8);
      } else {
        for (unsigned h = 0; h < bits; h += 16) {
          data = (data & ~(0xFFFFu << h)) | (reverse_bits((data >> h) & 0xFFFFu, 16) << h);
        }
      }
      break;
    case 3: data = reverse_bits(data, bits); break;  // by word (the access width)
    default: break;
  }
  const unsigned n = poly_bits();
  const uint32_t top = 1u << (n - 1), mask = mask_of(n), poly = pol_ & mask;
  uint32_t crc = crc_ & mask;
  if (n >= 8) {  // a byte at a time, most significant byte first
    if (table_poly_ != poly || table_bits_ != n) {
      for (uint32_t b = 0; b < 256; ++b) {
        uint32_t r = b << (n - 8);
        for (int i = 0; i < 8; ++i) r = ((r & top) ? (r << 1) ^ poly : r << 1) & mask;
        table_[b] = r;
      }
      table_poly_ = poly;
      table_bits_ = n;
    }
    for (int shift = static_cast<int>(bits) - 8; shift >= 0; shift -= 8) {
      const uint32_t byte = (data >> shift) & 0xFFu;
      crc = ((crc << 8) ^ table_[((crc >> (n - 8)) ^ byte) & 0xFFu]) & mask;
    }
  } else {
    for (unsigned i = bits; i-- > 0;) {
      const bool bit = ((data >> i) & 1u) != 0;
      const bool msb = (crc & top) != 0;
      crc = (crc << 1) & mask;
      if (bit != msb) crc ^= poly;
    }
  }
  crc_ = crc;
}

bool CrcUnit::read(uint32_t offset, unsigned size, uint32_t &v) {
  switch (offset & ~3u) {
    case 0x00: {
      wait_done();
      const unsigned n = poly_bits();
      uint32_t out = crc_ & mask_of(n);
      if (cr_ & kCrRevOut) out = reverse_bits(out, n);
      v = out;
      break;
    }
    case 0x04: v = idr_; break;
    case 0x08: v = cr_; break;
    case 0x10: v = init_; break;
    case 0x14: v = pol_; break;
    default: return false;
  }
  v >>= 8 * (offset & 3u);
  if (size < 4) v &= (1u << (8 * size)) - 1u;
  return true;
}

bool CrcUnit::write(uint32_t offset, unsigned size, uint32_t v) {
  if (offset == 0x00) {  // DR: the access width is the data width
    const unsigned bits = 8 * size;
    const uint64_t start = clock_.cycles > busy_until_ ? clock_.cycles : busy_until_;
    clock_.cycles = start;  // stalled until the previous computation is done
    feed(v & mask_of(bits), bits);
    busy_until_ = start + size;  // 1, 2 or 4 AHB cycles (HCLK = core clock)
    return true;
  }
  if ((offset & 3u) != 0 || size != 4) return false;  // the other registers: 32-bit only
  switch (offset) {
    case 0x04: idr_ = v; return true;
    case 0x08:
      cr_ = v & 0xF8u;
      if (v & kCrReset) {  // RESET: DR = INIT (the bit reads back 0)
        wait_done();
        crc_ = init_;
      }
      return true;
    case 0x10: init_ = v; return true;
    case 0x14: pol_ = v; return true;
    default: return false;
  }
}

}  // namespace sf::emu
