#include "dma.hpp"

#include "core.hpp"

namespace sf::emu {

namespace {
constexpr uint32_t kEn = 1u << 0, kTcie = 1u << 1, kHtie = 1u << 2, kTeie = 1u << 3, kDir = 1u << 4;
constexpr uint32_t kCirc = 1u << 5, kPinc = 1u << 6, kMinc = 1u << 7, kMem2Mem = 1u << 14;
constexpr uint32_t kSizes = 0xFu << 8;  // PSIZE 9:8, MSIZE 11:10 (00 = 8 bits)
constexpr uint32_t kCcrWritable = 0x7FFFu;
// Read-only while EN = 1 (RM0440 13.6.3): DIR, CIRC, PINC, MINC, PSIZE, MSIZE, MEM2MEM. The
// interrupt enables and PL are not read-only but must not be written while enabled.
constexpr uint32_t kCcrLockedWhileEnabled = 0x4FF0u;
constexpr uint32_t kGif = 1u, kTcif = 2u, kHtif = 4u, kTeif = 8u;
constexpr uint32_t kChannelStride = 0x14;

uint32_t ccr_offset(unsigned index) { return 0x08 + kChannelStride * index; }
}  // namespace

void Dma::reset() {
  ch_.fill(Channel{});
  isr_ = 0;
  last_isr_ = 0xFFFFFFFFu;
}

void Dma::report(uint32_t address, uint32_t value, bool write, const char *what) {
  log_.report({address, pc_, value, 4, write}, what);
}

bool Dma::line(unsigned i) const {
  const uint32_t flags = (isr_ >> (4 * i)) & 0xFu;
  const uint32_t ccr = ch_[i].ccr;
  return ((flags & kTcif) && (ccr & kTcie)) || ((flags & kHtif) && (ccr & kHtie)) || ((flags & kTeif) && (ccr & kTeie));
}

uint32_t Dma::lines(unsigned word) const {
  uint32_t v = 0;
  for (unsigned i = 0; i < kDmaChannels; ++i) {
    if (irq(i) / 32 == word && line(i)) v |= 1u << (irq(i) % 32);
  }
  return v;
}

void Dma::raise(unsigned i, uint32_t flags) {
  if (!flags) return;
  const bool was = line(i);
  isr_ |= (flags | kGif) << (4 * i);  // GIF: an event occurred (cleared by CGIF only)
  if (!was && line(i) && hooks_.line_rose) hooks_.line_rose(irq(i));
}

void Dma::transfer_error(unsigned i) {
  ch_[i].ccr &= ~kEn;  // hardware disables the channel on a transfer error
  raise(i, kTeif);
}

Dma::Channel *Dma::routed(unsigned request, unsigned &index) {
  if (hooks_.clocked && !hooks_.clocked()) return nullptr;
  // Two enabled channels on one request is "unpredictable" on silicon (RM0440 13.3.2); the
  // lowest channel number serves it here.
  for (unsigned i = 0; i < kDmaChannels; ++i) {
    Channel &c = ch_[i];
    if (mux_.request(i) == request && (c.ccr & kEn) && c.cndtr > 0) {
      index = i;
      return &c;
    }
  }
  return nullptr;
}

bool Dma::peripheral_ok(unsigned i, uint32_t dr_address, bool to_memory) {
  const Channel &c = ch_[i];
  if (c.cpar != dr_address) {
    report(c.cpar, c.ccr, !to_memory, "DMA1: CPAR is not the DR of the SPI whose request the DMAMUX routes here");
    transfer_error(i);
    return false;
  }
  const bool dir_ok = ((c.ccr & kDir) != 0) == !to_memory;
  if (!dir_ok || (c.ccr & (kPinc | kMem2Mem | kSizes))) {
    report(kDma1Base + ccr_offset(i), c.ccr, true,
           "DMA1: only 8-bit SPI DR transfers in the request's direction, no PINC/MEM2MEM, are modelled");
    transfer_error(i);
    return false;
  }
  return true;
}

uint32_t Dma::memory_address(const Channel &c) const { return c.cmar + ((c.ccr & kMinc) ? c.moved : 0); }

bool Dma::memory_read(uint32_t a, uint8_t &byte) const {
  if (flash_ && a >= kFlashBase && a - kFlashBase < flash_->size()) {
    byte = (*flash_)[a - kFlashBase];
    return true;
  }
  if (sram_ && a >= kSramBase && a - kSramBase < sram_->size()) {
    byte = (*sram_)[a - kSramBase];
    return true;
  }
  return false;
}

bool Dma::memory_write(uint32_t a, uint8_t byte) {
  // Code is never run from SRAM by the firmware: no translated code to invalidate here.
  if (sram_ && a >= kSramBase && a - kSramBase < sram_->size()) {
    (*sram_)[a - kSramBase] = byte;
    return true;
  }
  return false;
}

void Dma::item_done(unsigned i) {
  Channel &c = ch_[i];
  ++c.moved;
  --c.cndtr;
  uint32_t flags = 0;
  if (c.cndtr == c.reload / 2) flags |= kHtif;
  if (c.cndtr == 0) {
    flags |= kTcif;
    if (c.ccr & kCirc) {
      c.cndtr = c.reload;
      c.moved = 0;
    }
  }
  raise(i, flags);
}

bool Dma::peripheral_to_memory(unsigned request, uint32_t dr_address, uint8_t byte) {
  unsigned i = 0;
  Channel *c = routed(request, i);
  if (!c) return false;
  // The byte has left the RX FIFO whatever happens next (the DMA read the DR).
  if (!peripheral_ok(i, dr_address, true)) return true;
  if (!memory_write(memory_address(*c), byte)) {
    transfer_error(i);
    return true;
  }
  item_done(i);
  return true;
}

bool Dma::memory_to_peripheral(unsigned request, uint32_t dr_address, uint8_t &byte) {
  unsigned i = 0;
  Channel *c = routed(request, i);
  if (!c || !peripheral_ok(i, dr_address, false)) return false;
  if (!memory_read(memory_address(*c), byte)) {
    transfer_error(i);
    return false;
  }
  item_done(i);
  return true;
}

bool Dma::read_word(uint32_t off, uint32_t &v) {
  if (hooks_.sync) hooks_.sync();
  if (off == 0x00) {
    v = isr_;
    // Spinning on an unchanged ISR while a transfer runs: skip to the next request, as the
    // spin would have (the SPI SR poll does the same).
    const uint64_t next = (v == last_isr_ && hooks_.next_event) ? hooks_.next_event() : UINT64_MAX;
    if (next != UINT64_MAX && next > clock_.cycles) {
      clock_.cycles = next;
      if (hooks_.sync) hooks_.sync();
      v = isr_;
    }
    last_isr_ = v;
    return true;
  }
  last_isr_ = 0xFFFFFFFFu;
  if (off == 0x04) {
    v = 0;
    return true;
  }  // IFCR is write-only
  if (off < 0x08 || off >= 0x08 + kChannelStride * kDmaChannels) return false;
  const Channel &c = ch_[(off - 0x08) / kChannelStride];
  switch ((off - 0x08) % kChannelStride) {
    case 0x00: v = c.ccr; return true;
    case 0x04: v = c.cndtr; return true;
    case 0x08: v = c.cpar; return true;
    case 0x0C: v = c.cmar; return true;
    default: return false;  // 0x18 + 0x14 x: reserved
  }
}

void Dma::write_ccr(unsigned i, uint32_t v) {
  Channel &c = ch_[i];
  v &= kCcrWritable;
  if (c.ccr & kEn) {
    if ((v & kEn) && ((v ^ c.ccr) & kCcrWritable & ~kEn)) {
      report(kDma1Base + ccr_offset(i), v, true, "DMA1: CCR changed while the channel is enabled");
    }
    v = (c.ccr & kCcrLockedWhileEnabled) | (v & ~kCcrLockedWhileEnabled);
  } else if (v & kEn) {
    c.reload = c.cndtr;
    c.moved = 0;
  }
  const bool was = line(i);
  const bool enabling = (v & kEn) && !(c.ccr & kEn);
  c.ccr = v;
  if (!was && line(i) && hooks_.line_rose) hooks_.line_rose(irq(i));  // an IE set on a set flag
  if (enabling && hooks_.requests_may_flow) hooks_.requests_may_flow();
}

bool Dma::write_word(uint32_t off, uint32_t v) {
  if (hooks_.sync) hooks_.sync();
  last_isr_ = 0xFFFFFFFFu;
  if (off == 0x00) return true;  // ISR is read-only
  if (off == 0x04) {
    for (unsigned i = 0; i < kDmaChannels; ++i) {
      uint32_t clear = (v >> (4 * i)) & 0xFu;
      if (clear & kGif) clear = 0xFu;  // CGIF clears all four flags of the channel
      isr_ &= ~(clear << (4 * i));
    }
    return true;
  }
  if (off < 0x08 || off >= 0x08 + kChannelStride * kDmaChannels) return false;
  const unsigned i = (off - 0x08) / kChannelStride;
  Channel &c = ch_[i];
  const uint32_t reg = (off - 0x08) % kChannelStride;
  if (reg == 0x00) {
    write_ccr(i, v);
    return true;
  }
  if (reg > 0x0C) return false;
  if (c.ccr & kEn) {  // CNDTR/CPAR/CMAR are read-only while enabled: the write is lost
    report(kDma1Base + off, v, true, "DMA1: CNDTR/CPAR/CMAR written while the channel is enabled (ignored)");
    return true;
  }
  if (reg == 0x04) c.cndtr = v & 0xFFFFu;
  if (reg == 0x08) c.cpar = v;
  if (reg == 0x0C) c.cmar = v;
  return true;
}

}  // namespace sf::emu
