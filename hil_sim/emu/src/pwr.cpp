#include "pwr.hpp"

namespace sf::emu {

namespace {
constexpr uint32_t kCr1Reset = 0x00000200u;  // VOS = 01: range 1
constexpr uint32_t kCr5Reset = 0x00000100u;  // R1MODE = 1: range 1 normal mode
constexpr uint32_t kR1Mode = 1u << 8;
constexpr uint32_t kVosf = 1u << 10;
}  // namespace

void Pwr::reset() {
  cr1_ = kCr1Reset;
  cr5_ = kCr5Reset;
  settled_at_ = 0;
  boost_late_ = false;
}

bool Pwr::boost_ok(std::string *why) const {
  auto fail = [why](const char *text) {
    if (why) *why = text;
    return false;
  };
  if (cr5_ & kR1Mode) return fail("PWR_CR5.R1MODE is 1: range 1 boost mode (needed above 150 MHz) not set");
  if (boost_late_) return fail("PWR_CR5.R1MODE cleared after SYSCLK went to 170 MHz (RM0440 6.1.5: before)");
  return true;
}

bool Pwr::read_word(uint32_t off, uint32_t &v) {
  switch (off) {
    case 0x00: v = cr1_; return true;
    case 0x14: v = clock_.cycles < settled_at_ ? kVosf : 0u; return true;  // SR2
    case 0x80: v = cr5_; return true;
    default: return false;
  }
}

bool Pwr::write_word(uint32_t off, uint32_t v) {
  switch (off) {
    case 0x00:
      if ((v & 0x600u) != (cr1_ & 0x600u)) settled_at_ = clock_.cycles + kSettleCycles;
      cr1_ = v & 0x0000071Fu;
      return true;
    case 0x80:
      if ((cr5_ & kR1Mode) && !(v & kR1Mode)) {
        settled_at_ = clock_.cycles + kSettleCycles;
        boost_late_ = sysclk_high_();
      }
      cr5_ = v & kR1Mode;
      return true;
    default: return false;
  }
}

}  // namespace sf::emu
