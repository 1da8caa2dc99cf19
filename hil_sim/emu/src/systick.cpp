#include "systick.hpp"

namespace sf::emu {

void SysTick::reset() {
  csr_ = 0;
  rvr_ = 0;
  frozen_value_ = 0;
  anchor_ = clock_.cycles;
  flag_cleared_at_ = pend_cleared_at_ = clock_.cycles;
}

bool SysTick::last_wrap(uint64_t now, uint64_t &wrap) const {
  if (!running() || now < anchor_ + period()) return false;
  wrap = anchor_ + (now - anchor_) / period() * period();
  return true;
}

uint32_t SysTick::read_cvr() const {
  if (!running()) return frozen_value_;
  const uint64_t phase = (clock_.cycles - anchor_) % period() / divider();
  // One tick after reaching 0 the counter reloads RVR, then counts down to 0 again.
  return phase == 0 ? 0 : static_cast<uint32_t>(rvr_ + 1 - phase);
}

uint32_t SysTick::read_csr() {
  uint64_t wrap = 0;
  const bool flag = last_wrap(clock_.cycles, wrap) && wrap > flag_cleared_at_;
  flag_cleared_at_ = clock_.cycles;
  return (csr_ & 7u) | (flag ? 1u << 16 : 0u);
}

bool SysTick::pending() const {
  uint64_t wrap = 0;
  return (csr_ & 2u) && last_wrap(clock_.cycles, wrap) && wrap > pend_cleared_at_;
}

uint64_t SysTick::next_interrupt_cycle() const {
  if (!running() || !(csr_ & 2u)) return UINT64_MAX;
  if (pending()) return clock_.cycles;
  const uint64_t now = clock_.cycles;
  return anchor_ + ((now - anchor_) / period() + 1) * period();
}

void SysTick::freeze() { frozen_value_ = read_cvr(); }

void SysTick::start() {
  // Continue from the frozen value: the counter is at `frozen_value_` now.
  const uint64_t now = clock_.cycles;
  const uint64_t into = frozen_value_ == 0 ? 0 : static_cast<uint64_t>(rvr_ + 1 - frozen_value_) * divider();
  anchor_ = now >= into ? now - into : 0;
}

void SysTick::write_csr(uint32_t value) {
  const bool was_running = running();
  if (was_running) freeze();
  csr_ = value & 7u;
  if (running()) start();
}

void SysTick::write_rvr(uint32_t value) {
  const bool was_running = running();
  if (was_running) freeze();
  rvr_ = value & 0x00FF'FFFFu;
  if (frozen_value_ > rvr_) frozen_value_ = rvr_;
  if (running()) start();
}

void SysTick::write_cvr() {
  const bool was_running = running();
  frozen_value_ = 0;
  if (was_running) anchor_ = clock_.cycles;
  flag_cleared_at_ = clock_.cycles;
}

}  // namespace sf::emu
