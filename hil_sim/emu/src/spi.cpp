#include "spi.hpp"

namespace sf::emu {

namespace {
constexpr uint32_t kCr1Mstr = 1u << 2, kCr1Spe = 1u << 6, kCr1Ssi = 1u << 8, kCr1Ssm = 1u << 9;
constexpr uint32_t kCr1Unsupported =
    (1u << 7) | (1u << 10) | (1u << 13) | (1u << 15);  // LSBFIRST RXONLY CRCEN BIDIMODE
constexpr uint32_t kCr2Rxdmaen = 1u << 0, kCr2Txdmaen = 1u << 1, kCr2Ssoe = 1u << 2, kCr2Frxth = 1u << 12;
constexpr uint32_t kCr2Ldma = 3u << 13;  // LDMA_RX/LDMA_TX: odd counts of 16-bit packed items
constexpr size_t kFifoBytes = 4;
}  // namespace

void Spi::reset() {
  cr1_ = 0;
  cr2_ = 0x0700;
  crcpr_ = 7;
  tx_.clear();
  rx_.clear();
  busy_ = ovr_ = modf_ = ovr_seen_in_sr_ = false;
}

void Spi::report(uint32_t offset, unsigned size, uint32_t value, bool write) {
  log_.report({base_ + offset, pc_, value, static_cast<uint8_t>(size), write}, name_);
}

void Spi::start_next(uint64_t at) {
  shifting_ = tx_.front();
  tx_.pop_front();
  busy_ = true;
  done_at_ = at + byte_cycles();
}

void Spi::advance() {
  const uint64_t now = clock_.cycles;
  while (busy_ && done_at_ <= now) {
    uint8_t miso = 0xFF;  // MISO pulled up when nothing drives it
    SpiSlave *slave = selected_();
    if (slave && wired_()) {
      const SpiLine line{((cr1_ >> 1) & 1u) * 2 + (cr1_ & 1u),
                         static_cast<double>(kCoreHz) / static_cast<double>(2u << ((cr1_ >> 3) & 7u))};
      miso = slave->exchange(shifting_, line, done_at_);
      if (bit_error_rate_ > 0.0 && prng_) {
        for (int b = 0; b < 8; ++b) {
          if (prng_->chance(bit_error_rate_)) {
            miso ^= static_cast<uint8_t>(1u << b);
            ++bit_errors_;
          }
        }
      }
    }
    ++bytes_;
    if (rx_.size() < kFifoBytes) {
      rx_.push_back(miso);
    } else {
      ovr_ = true;  // RX FIFO full: the new byte is lost
    }
    busy_ = false;
    const uint64_t at = done_at_;
    if (!tx_.empty() && enabled()) start_next(at);
    serve_dma(at);
  }
}

void Spi::serve_dma(uint64_t at) {
  if (!dma_requests_enabled()) return;
  const uint32_t dr = base_ + 0x0C;
  if (cr2_ & kCr2Rxdmaen) {
    const size_t rxne = (cr2_ & kCr2Frxth) ? 1 : 2;
    while (rx_.size() >= rxne && dma_->peripheral_to_memory(rx_request_, dr, rx_.front())) rx_.pop_front();
  }
  if (cr2_ & kCr2Txdmaen) {
    uint8_t byte = 0;
    while (tx_.size() <= kFifoBytes / 2 && dma_->memory_to_peripheral(tx_request_, dr, byte)) {
      tx_.push_back(byte);
      if (enabled() && (cr1_ & kCr1Mstr) && !busy_) start_next(at);
    }
  }
}

uint32_t Spi::status() {
  const size_t need = (cr2_ & kCr2Frxth) ? 1 : 2;
  uint32_t sr = 0;
  if (rx_.size() >= need) sr |= 1u;            // RXNE
  if (tx_.size() <= kFifoBytes / 2) sr |= 2u;  // TXE
  if (modf_) sr |= 1u << 5;
  if (ovr_) sr |= 1u << 6;
  if (busy_ || (enabled() && !tx_.empty())) sr |= 1u << 7;             // BSY
  sr |= static_cast<uint32_t>(rx_.size() < 3 ? rx_.size() : 3) << 9;   // FRLVL
  sr |= static_cast<uint32_t>(tx_.size() < 3 ? tx_.size() : 3) << 11;  // FTLVL
  return sr;
}

void Spi::write_cr1(uint32_t v) {
  if (v & kCr1Unsupported) report(0x00, 4, v, true);
  const bool enabling = (v & kCr1Spe) && !enabled();
  cr1_ = v & 0xFFFFu;
  if (enabling && (cr1_ & kCr1Mstr)) {
    // Master with NSS low (software SSI = 0, or hardware NSS without SSOE): mode fault,
    // which clears SPE and MSTR as on silicon.
    const bool nss_low = (cr1_ & kCr1Ssm) ? !(cr1_ & kCr1Ssi) : !(cr2_ & kCr2Ssoe);
    if (nss_low) {
      modf_ = true;
      cr1_ &= ~(kCr1Spe | kCr1Mstr);
      return;
    }
  }
  if (enabled() && !busy_ && !tx_.empty()) start_next(clock_.cycles);
  serve_dma(clock_.cycles);
}

bool Spi::read(uint32_t offset, unsigned size, uint32_t &v) {
  advance();
  if (offset != 0x08) last_sr_ = 0xFFFFFFFFu;
  switch (offset) {
    case 0x00: v = cr1_; return true;
    case 0x04: v = cr2_; return true;
    case 0x08:
      v = status();
      if (v == last_sr_ && busy_ && done_at_ > clock_.cycles) {
        clock_.cycles = done_at_;  // spinning on an unchanged SR: skip to the next change
        advance();
        v = status();
      }
      last_sr_ = v;
      ovr_seen_in_sr_ = ovr_;
      return true;
    case 0x0C: {
      v = 0;
      const unsigned n = size >= 2 ? 2 : 1;  // 16-bit read pops two 8-bit frames (packing)
      for (unsigned i = 0; i < n && !rx_.empty(); ++i) {
        v |= static_cast<uint32_t>(rx_.front()) << (8 * i);
        rx_.pop_front();
      }
      if (ovr_seen_in_sr_) ovr_ = ovr_seen_in_sr_ = false;  // OVR: read DR after SR clears it
      return true;
    }
    case 0x10: v = crcpr_; return true;
    case 0x14:
    case 0x18: v = 0; return true;  // CRC unit unused (CRCEN is reported)
    default: return false;
  }
}

bool Spi::write(uint32_t offset, unsigned size, uint32_t v) {
  advance();
  last_sr_ = 0xFFFFFFFFu;
  switch (offset) {
    case 0x00: write_cr1(v); return true;
    case 0x04:
      if (((v >> 8) & 0xFu) != 7u || (v & kCr2Ldma)) report(0x04, size, v, true);  // 8-bit frames only
      cr2_ = v & 0x7FFFu;
      serve_dma(clock_.cycles);
      return true;
    case 0x08:
      if (v & (1u << 4)) return true;  // CRCERR is write-zero-to-clear; nothing sets it
      return true;
    case 0x0C: {
      const unsigned n = size >= 2 ? 2 : 1;  // 16-bit write sends two 8-bit frames
      for (unsigned i = 0; i < n; ++i) {
        if (tx_.size() < kFifoBytes) tx_.push_back(static_cast<uint8_t>(v >> (8 * i)));
      }
      if (enabled() && (cr1_ & kCr1Mstr) && !busy_) start_next(clock_.cycles);
      return true;
    }
    case 0x10: crcpr_ = v & 0xFFFFu; return true;
    default: return false;
  }
}

}  // namespace sf::emu
