// SysTick (ARMv7-M B3.3) on the virtual clock, evaluated lazily: the counter value, COUNTFLAG
// and the pending state are computed from the cycle count at each access, so SysTick costs
// nothing between accesses. Clock source: the core clock (CLKSOURCE is read as written; the
// external reference, HCLK/8, is honoured too).
#pragma once

#include <cstdint>

#include "virtual_clock.hpp"

namespace sf::emu {

class SysTick {
 public:
  explicit SysTick(const VirtualClock &clock) : clock_(clock) {}
  void reset();
  uint32_t read_csr();  // clears COUNTFLAG
  uint32_t read_cvr() const;
  uint32_t rvr() const { return rvr_; }
  uint32_t calib() const { return 0x4000'0000u | (kCoreHz / 8 / 1000 - 1); }  // NOREF=0, SKEW=1
  void write_csr(uint32_t value);
  void write_rvr(uint32_t value);
  void write_cvr();      // any write clears the counter and COUNTFLAG
  bool pending() const;  // a wrap with TICKINT set since the last PENDSTCLR
  void clear_pending() { pend_cleared_at_ = clock_.cycles; }
  // Cycle of the next wrap that would set the interrupt pending, or UINT64_MAX if none.
  uint64_t next_interrupt_cycle() const;

 private:
  uint64_t period() const { return static_cast<uint64_t>(rvr_ + 1) * divider(); }
  uint64_t divider() const { return (csr_ & 4u) ? 1 : 8; }
  bool running() const { return (csr_ & 1u) && rvr_ != 0; }
  // Latest wrap at or before `now` (only valid when running and one exists).
  bool last_wrap(uint64_t now, uint64_t &wrap) const;
  void freeze();
  void start();

  const VirtualClock &clock_;
  uint32_t csr_ = 0;
  uint32_t rvr_ = 0;
  uint32_t frozen_value_ = 0;  // counter while stopped
  uint64_t anchor_ = 0;        // cycle at which the counter was 0 (running)
  uint64_t flag_cleared_at_ = 0;
  uint64_t pend_cleared_at_ = 0;
};

}  // namespace sf::emu
