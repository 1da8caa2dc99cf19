// The Cortex-M4 private peripherals Unicorn does not model (PLATFORM.md): the System Control
// Space page at 0xE000_E000 (SysTick, NVIC enable/pending/priority registers, SCB incl.
// AIRCR reset and CPACR, CoreDebug DEMCR, FPU context registers) and the DWT at 0xE000_1000
// (CYCCNT on the virtual clock, gated by DEMCR.TRCENA and DWT_CTRL.CYCCNTENA).
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "mmio.hpp"
#include "systick.hpp"

namespace sf::emu {

constexpr uint32_t kScsBase = 0xE000E000;
constexpr uint32_t kDwtBase = 0xE0001000;

class Scs : public WordPeripheral {
 public:
  Scs(const VirtualClock &clock, std::function<void()> system_reset_request)
      : systick_(clock), reset_request_(std::move(system_reset_request)) {}
  const char *name() const override { return "SCS (SysTick/NVIC/SCB)"; }
  void reset() override;

  SysTick &systick() { return systick_; }
  const SysTick &systick_const() const { return systick_; }
  bool irq_enabled(unsigned irq) const { return (iser_[irq / 32] >> (irq % 32)) & 1u; }
  void set_irq_pending(unsigned irq) { ispr_[irq / 32] |= 1u << (irq % 32); }
  // Level-sensitive interrupt lines (word w: IRQs 32 w .. 32 w + 31 asserted now): an asserted
  // line reads as pending in ISPR/ICPR and pends again right after an ICPR write.
  void set_irq_lines(std::function<uint32_t(unsigned word)> lines) { lines_ = std::move(lines); }
  // An interrupt enabled in ISER is pending (latched or its line asserted): wakes `wfi`.
  bool enabled_irq_pending();
  bool enabled_irq_latched() const;  // the same from ISPR alone (no line sampled)
  bool trace_enabled() const { return (demcr_ >> 24) & 1u; }
  bool sleep_deep() const { return (scr_ >> 2) & 1u; }
  uint32_t cpacr() const { return cpacr_; }
  // Called before DEMCR.TRCENA changes (the DWT counter stops or starts with it).
  void on_trace_enable_change(std::function<void()> callback) { trace_change_ = std::move(callback); }

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  SysTick systick_;
  std::function<void()> reset_request_;
  std::function<void()> trace_change_;
  std::function<uint32_t(unsigned)> lines_;
  uint32_t pending_word(unsigned word);
  std::array<uint32_t, 16> iser_{};
  std::array<uint32_t, 16> ispr_{};
  std::array<uint8_t, 496> ipr_{};
  std::array<uint32_t, 3> shpr_{};
  uint32_t vtor_ = 0, scr_ = 0, ccr_ = 0x200, shcsr_ = 0, cpacr_ = 0, demcr_ = 0, dhcsr_ = 0;
  uint32_t fpccr_ = 0xC0000000u, fpcar_ = 0, fpdscr_ = 0, aircr_prigroup_ = 0;
};

class Dwt : public WordPeripheral {
 public:
  Dwt(const VirtualClock &clock, const Scs &scs) : clock_(clock), scs_(scs) {}
  const char *name() const override { return "DWT"; }
  void reset() override;
  // DEMCR.TRCENA is about to change: keep the count reached so far.
  void freeze_count();

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  bool counting() const { return (ctrl_ & 1u) && scs_.trace_enabled(); }
  uint32_t cyccnt() const;

  const VirtualClock &clock_;
  const Scs &scs_;
  uint32_t ctrl_ = 0x40000000u;  // NUMCOMP = 4, CYCCNTENA = 0
  uint32_t base_ = 0;            // CYCCNT at anchor_
  uint64_t anchor_ = 0;
};

}  // namespace sf::emu
