#include "dmamux.hpp"

namespace sf::emu {

namespace {
constexpr uint32_t kCcrRequestId = 0x7Fu;
// SOIE 8, EGE 9, SE 16, SPOL 18:17, NBREQ 23:19, SYNC_ID 28:24: stored, read back, reported.
constexpr uint32_t kCcrWritable = 0x1FFF037Fu;
constexpr uint32_t kRgcrWritable = 0x00FF011Fu;  // SIG_ID 4:0, OIE 8, GE 16, GPOL 18:17, GNBREQ 23:19
}  // namespace

void DmaMux::reset() {
  ccr_.fill(0);
  rgcr_.fill(0);
}

void DmaMux::report(uint32_t offset, uint32_t value) {
  log_.report({kDmamuxBase + offset, pc_, value, 4, true}, "DMAMUX1 (only DMAREQ_ID routing is modelled)");
}

bool DmaMux::read_word(uint32_t off, uint32_t &v) {
  if (off < 4 * kDmamuxChannels) {
    v = ccr_[off / 4];
    return true;
  }
  if (off >= 0x100 && off < 0x110) {
    v = rgcr_[(off - 0x100) / 4];
    return true;
  }
  switch (off) {
    case 0x80:
    case 0x140: v = 0; return true;  // CSR, RGSR: no synchronisation/trigger overrun
    case 0x84:
    case 0x144: v = 0; return true;  // CFR, RGCFR: write-only clear registers
    default: return false;
  }
}

bool DmaMux::write_word(uint32_t off, uint32_t v) {
  if (off < 4 * kDmamuxChannels) {
    if (v & kCcrWritable & ~kCcrRequestId) report(off, v);
    ccr_[off / 4] = v & kCcrWritable;
    if (routing_changed_) routing_changed_();
    return true;
  }
  if (off >= 0x100 && off < 0x110) {
    if (v & kRgcrWritable) report(off, v);
    rgcr_[(off - 0x100) / 4] = v & kRgcrWritable;
    return true;
  }
  switch (off) {
    case 0x84:
    case 0x144: return true;  // clear flags: none is ever set
    case 0x80:
    case 0x140: return true;  // read-only status: the write has no effect
    default: return false;
  }
}

}  // namespace sf::emu
