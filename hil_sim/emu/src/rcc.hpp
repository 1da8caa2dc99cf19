// Reset and clock control (RM0440 7.4): oscillator and PLL enables with their ready flags
// (HSE start-up and PLL lock take virtual time), clock switch, bus prescalers, peripheral
// clock enables (a peripheral whose clock is off ignores the firmware, see Gated), kernel
// clock selection, reset flags in RCC_CSR.
//
// Virtual time always runs at 170 MHz (foot_mcu.hpp): the few microseconds the firmware
// spends on HSI16 before switching to the PLL are counted at the PLL rate. The clock tree the
// firmware programs is checked against firmware/BOARD.md (clock_tree_ok()). Reading CR twice
// with no change while an oscillator or the PLL is starting stalls until it is ready.
#pragma once

#include <cstdint>
#include <string>

#include "mmio.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kRccBase = 0x40021000;

// Which enable bit gates a peripheral: register offset in RCC and bit.
struct ClockGate {
  uint32_t enr_offset;
  unsigned bit;
};
constexpr ClockGate kGateGpioA{0x4C, 0}, kGateGpioB{0x4C, 1}, kGateGpioC{0x4C, 2};
constexpr ClockGate kGateSpi1{0x60, 12}, kGateSpi2{0x58, 14}, kGateFdcan{0x58, 25};
constexpr ClockGate kGatePwr{0x58, 28};
constexpr ClockGate kGateDma1{0x48, 0}, kGateDmamux{0x48, 2}, kGateCrc{0x48, 12};

enum class ResetCause { power_on, pin, software, watchdog };

class Rcc : public WordPeripheral {
 public:
  explicit Rcc(VirtualClock &clock) : clock_(clock) { power_on(); }
  const char *name() const override { return "RCC"; }
  void reset() override;  // system reset: registers to reset values, CSR flags kept
  void power_on();
  void set_reset_cause(ResetCause cause);

  bool enabled(ClockGate gate) const;
  // True once SYSCLK is the PLL at 170 MHz from HSE 8 MHz as firmware/BOARD.md specifies,
  // with FDCAN on PLLQ; otherwise `why` says what differs.
  bool clock_tree_ok(std::string *why) const;
  uint32_t csr() const { return csr_; }
  // SYSCLK runs from the PLL (CFGR.SWS = 3).
  bool sysclk_is_pll() const { return (read_cfgr() >> 2 & 3u) == 3u; }

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  uint32_t read_cr() const;
  uint32_t read_cfgr() const;

  // Next cycle at which a ready flag the firmware may be polling comes up (UINT64_MAX: none).
  uint64_t next_ready_cycle() const;

  VirtualClock &clock_;
  uint32_t last_cr_ = 0xFFFFFFFFu;
  uint32_t cr_ = 0, icscr_ = 0, cfgr_ = 0, pllcfgr_ = 0, cier_ = 0, ccipr_ = 0, ccipr2_ = 0;
  uint32_t bdcr_ = 0, csr_ = 0, crrcr_ = 0;
  uint32_t enr_[7] = {};  // AHB1, AHB2, AHB3, (gap), APB1R1, APB1R2, APB2 enables
  uint32_t rstr_[7] = {};
  uint64_t hse_on_at_ = 0, pll_on_at_ = 0, lsi_on_at_ = 0;
};

}  // namespace sf::emu
