// Power control (RM0440 6.4): the main regulator's range 1 boost mode that SYSCLK above
// 150 MHz needs. CR1 (VOS, reset range 1), SR2 (VOSF while the regulator moves to the new
// level), CR5 (R1MODE: 1 = range 1 normal at reset, 0 = boost). Any other PWR register is
// unmodelled (reported). Clearing R1MODE raises VOSF for kSettleCycles; boost_ok() tells
// whether boost was requested while SYSCLK was not yet above 150 MHz (the order RM0440 6.1.5
// asks for) and is in effect now.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "mmio.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kPwrBase = 0x40007000;

class Pwr : public WordPeripheral {
 public:
  // sysclk_high: true once SYSCLK runs from the 170 MHz PLL (the RCC's switch status).
  Pwr(VirtualClock &clock, std::function<bool()> sysclk_high) : clock_(clock), sysclk_high_(std::move(sysclk_high)) {
    reset();
  }
  const char *name() const override { return "PWR"; }
  void reset() override;
  bool boost_ok(std::string *why) const;

  // Regulator settling after a range change (no datasheet maximum for the boost step; the
  // firmware polls VOSF, so only the order matters): 10 us.
  static constexpr uint64_t kSettleCycles = kCoreHz / 100000;

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  VirtualClock &clock_;
  std::function<bool()> sysclk_high_;
  uint32_t cr1_ = 0, cr5_ = 0;
  uint64_t settled_at_ = 0;
  bool boost_late_ = false;  // R1MODE cleared only after SYSCLK went above 150 MHz
};

}  // namespace sf::emu
