// Independent watchdog (RM0440 42): key register (start 0xCCCC, reload 0xAAAA, unlock
// 0x5555), prescaler, reload and window registers with their update-busy flags, on the
// 32 kHz LSI in virtual time. Once started it cannot be stopped; when the down-counter
// reaches 0 (or a reload comes before the window opens) the MCU is reset.
#pragma once

#include <cstdint>

#include "mmio.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kIwdgBase = 0x40003000;
constexpr uint64_t kLsiHz = 32'000;

class Iwdg : public WordPeripheral {
 public:
  explicit Iwdg(const VirtualClock &clock) : clock_(clock) {}
  const char *name() const override { return "IWDG"; }
  void reset() override;
  bool running() const { return running_; }
  // Cycle at which the counter reaches 0 (UINT64_MAX while stopped).
  uint64_t expiry_cycle() const;
  // A window violation (reload too early) asks for a reset at once.
  bool window_violation() const { return window_violation_; }

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  uint64_t cycles_per_count() const { return kCoreHz * (4ull << (pr_ < 6 ? pr_ : 6)) / kLsiHz; }
  uint32_t counter() const;
  void reload();

  const VirtualClock &clock_;
  bool running_ = false, unlocked_ = false, window_violation_ = false;
  uint32_t pr_ = 0, rlr_ = 0xFFF, winr_ = 0xFFF;
  uint64_t reloaded_at_ = 0;  // cycle of the last reload (counter = rlr then)
  uint32_t reload_value_ = 0xFFF;
  uint64_t pvu_until_ = 0, rvu_until_ = 0, wvu_until_ = 0;
};

}  // namespace sf::emu
