#include "rcc.hpp"

#include <algorithm>

namespace sf::emu {

namespace {
// Start-up times (STM32G474 datasheet typical values): HSE crystal 2 ms, PLL lock 40 us,
// LSI 80 us; HSI16 is ready at reset.
constexpr uint64_t kHseStartupCycles = kCoreHz / 500;
constexpr uint64_t kPllLockCycles = kCoreHz / 25000;
constexpr uint64_t kLsiStartupCycles = kCoreHz / 12500;
constexpr uint32_t kHseOn = 1u << 16, kHseRdy = 1u << 17, kPllOn = 1u << 24, kPllRdy = 1u << 25;
constexpr uint32_t kHsiOn = 1u << 8, kHsiRdy = 1u << 10;

// ENR/RSTR register offsets -> array slot (AHB1 0x48, AHB2 0x4C, AHB3 0x50, APB1R1 0x58,
// APB1R2 0x5C, APB2 0x60; resets 0x20 lower).
int enr_slot(uint32_t offset) {
  switch (offset) {
    case 0x48: return 0;
    case 0x4C: return 1;
    case 0x50: return 2;
    case 0x58: return 4;
    case 0x5C: return 5;
    case 0x60: return 6;
    default: return -1;
  }
}
}  // namespace

void Rcc::power_on() {
  csr_ = 0x0C000000u;  // PINRSTF | BORRSTF after power-on
  reset();
}

void Rcc::reset() {
  cr_ = kHsiOn;  // RCC_CR after reset: HSI16 on (and ready, see read_cr)
  icscr_ = 0x40000000u;
  cfgr_ = 0x00000001u;  // SW = HSI16
  pllcfgr_ = 0x00001000u;
  cier_ = 0;
  ccipr_ = ccipr2_ = 0;
  crrcr_ = 0;
  for (auto &e : enr_) e = 0;
  for (auto &r : rstr_) r = 0;
  enr_[0] = 0x00000100u;  // FLASHEN
  enr_[4] = 0x00000400u;  // RTCAPBEN
  hse_on_at_ = pll_on_at_ = lsi_on_at_ = 0;
  csr_ &= 0xFF000000u;  // reset flags survive a system reset; LSION does not
}

void Rcc::set_reset_cause(ResetCause cause) {
  switch (cause) {
    case ResetCause::power_on: csr_ |= 0x0C000000u; break;
    case ResetCause::pin: csr_ |= 1u << 26; break;
    case ResetCause::software: csr_ |= (1u << 28) | (1u << 26); break;
    case ResetCause::watchdog: csr_ |= (1u << 29) | (1u << 26); break;
  }
}

bool Rcc::enabled(ClockGate gate) const {
  const int slot = enr_slot(gate.enr_offset);
  return slot >= 0 && ((enr_[slot] >> gate.bit) & 1u) && !((rstr_[slot] >> gate.bit) & 1u);
}

uint32_t Rcc::read_cr() const {
  uint32_t v = cr_ & ~(kHseRdy | kPllRdy);
  if ((cr_ & kHsiOn)) v |= kHsiRdy;
  if ((cr_ & kHseOn) && clock_.cycles >= hse_on_at_ + kHseStartupCycles) v |= kHseRdy;
  const bool pll_source_ready = ((pllcfgr_ & 3u) == 3u) ? (v & kHseRdy) : ((pllcfgr_ & 3u) == 2u);
  if ((cr_ & kPllOn) && pll_source_ready && clock_.cycles >= pll_on_at_ + kPllLockCycles) v |= kPllRdy;
  return v;
}

uint32_t Rcc::read_cfgr() const {
  // SWS follows SW once the selected source is ready.
  const uint32_t sw = cfgr_ & 3u;
  const uint32_t cr = read_cr();
  const bool ready = sw == 1 ? (cr & kHsiRdy) : sw == 2 ? (cr & kHseRdy) : sw == 3 ? (cr & kPllRdy) : true;
  const uint32_t sws = ready ? sw : 1u;
  return (cfgr_ & ~0xCu) | (sws << 2);
}

bool Rcc::clock_tree_ok(std::string *why) const {
  auto fail = [why](const char *text) {
    if (why) *why = text;
    return false;
  };
  if ((read_cfgr() >> 2 & 3u) != 3u) return fail("SYSCLK is not the PLL");
  if ((pllcfgr_ & 3u) != 3u) return fail("PLL source is not HSE");
  const uint32_t m = ((pllcfgr_ >> 4) & 0xFu) + 1, n = (pllcfgr_ >> 8) & 0x7Fu;
  const uint32_t r = 2 * (((pllcfgr_ >> 25) & 3u) + 1), q = 2 * (((pllcfgr_ >> 21) & 3u) + 1);
  if (m != 2 || n != 85 || r != 2) return fail("PLL is not 8 MHz / 2 * 85 / 2 = 170 MHz");
  if (!((pllcfgr_ >> 24) & 1u)) return fail("PLL R output not enabled");
  if (((cfgr_ >> 4) & 0xFu) >= 8 || ((cfgr_ >> 8) & 7u) >= 4 || ((cfgr_ >> 11) & 7u) >= 4) {
    return fail("AHB/APB prescalers are not 1");
  }
  if (((ccipr_ >> 24) & 3u) != 1u || q != 2 || !((pllcfgr_ >> 20) & 1u)) {
    return fail("FDCAN kernel clock is not PLLQ = 170 MHz");
  }
  return true;
}

uint64_t Rcc::next_ready_cycle() const {
  uint64_t next = UINT64_MAX;
  const uint64_t hse_ready = hse_on_at_ + kHseStartupCycles;
  if ((cr_ & kHseOn) && clock_.cycles < hse_ready) next = hse_ready;
  if ((cr_ & kPllOn) && clock_.cycles < pll_on_at_ + kPllLockCycles) {
    next = std::min(next, pll_on_at_ + kPllLockCycles);
  }
  return next;
}

bool Rcc::read_word(uint32_t off, uint32_t &v) {
  if (off == 0x00) {
    v = read_cr();
    if (v == last_cr_ && next_ready_cycle() != UINT64_MAX) {
      clock_.cycles = next_ready_cycle();  // spinning on a ready flag: skip to the change
      v = read_cr();
    }
    last_cr_ = v;
    return true;
  }
  last_cr_ = 0xFFFFFFFFu;
  const int slot = enr_slot(off);
  if (slot >= 0) {
    v = enr_[slot];
    return true;
  }
  const int rslot = off >= 0x20 ? enr_slot(off + 0x20) : -1;
  if (rslot >= 0 && off >= 0x28 && off <= 0x40) {
    v = rstr_[rslot];
    return true;
  }
  switch (off) {
    case 0x00: v = read_cr(); return true;
    case 0x04: v = icscr_; return true;
    case 0x08: v = read_cfgr(); return true;
    case 0x0C: v = pllcfgr_; return true;
    case 0x18: v = cier_; return true;
    case 0x1C: v = 0; return true;  // CIFR: ready interrupts are not used
    case 0x88: v = ccipr_; return true;
    case 0x90: v = bdcr_; return true;
    case 0x94: {
      const bool lsi_on = csr_ & 1u;
      v = csr_ | ((lsi_on && clock_.cycles >= lsi_on_at_ + kLsiStartupCycles) ? 2u : 0u);
      return true;
    }
    case 0x98: v = crrcr_; return true;
    case 0x9C: v = ccipr2_; return true;
    default: return false;
  }
}

bool Rcc::write_word(uint32_t off, uint32_t v) {
  const int slot = enr_slot(off);
  if (slot >= 0) {
    enr_[slot] = v;
    return true;
  }
  const int rslot = off >= 0x20 ? enr_slot(off + 0x20) : -1;
  if (rslot >= 0 && off >= 0x28 && off <= 0x40) {
    rstr_[rslot] = v;
    return true;
  }
  switch (off) {
    case 0x00: {
      if ((v & kHseOn) && !(cr_ & kHseOn)) hse_on_at_ = clock_.cycles;
      if ((v & kPllOn) && !(cr_ & kPllOn)) pll_on_at_ = clock_.cycles;
      cr_ = v & ~(kHseRdy | kPllRdy | kHsiRdy);
      return true;
    }
    case 0x04: icscr_ = v; return true;
    case 0x08: cfgr_ = v; return true;
    case 0x0C: pllcfgr_ = v; return true;
    case 0x18: cier_ = v; return true;
    case 0x20: return true;  // CICR: nothing to clear
    case 0x88: ccipr_ = v; return true;
    case 0x90: bdcr_ = v; return true;
    case 0x94:
      if ((v & 1u) && !(csr_ & 1u)) lsi_on_at_ = clock_.cycles;
      csr_ = (csr_ & 0xFE000000u) | (v & 1u);
      if (v & (1u << 23)) csr_ &= 0x00FFFFFFu;  // RMVF clears the reset flags
      return true;
    case 0x98: crrcr_ = v; return true;
    case 0x9C: ccipr2_ = v; return true;
    default: return false;
  }
}

}  // namespace sf::emu
