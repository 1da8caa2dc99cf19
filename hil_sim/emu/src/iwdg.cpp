#include "iwdg.hpp"

#include <algorithm>

namespace sf::emu {

namespace {
// A PR/RLR/WINR update crosses into the LSI domain: ~5 LSI periods (RM0440 42.3.6).
constexpr uint64_t kUpdateCycles = 5 * kCoreHz / kLsiHz;
}  // namespace

void Iwdg::reset() {
  running_ = unlocked_ = window_violation_ = false;
  pr_ = 0;
  rlr_ = reload_value_ = winr_ = 0xFFF;
  reloaded_at_ = pvu_until_ = rvu_until_ = wvu_until_ = 0;
}

uint32_t Iwdg::counter() const {
  const uint64_t counts = (clock_.cycles - reloaded_at_) / cycles_per_count();
  return counts >= reload_value_ ? 0 : reload_value_ - static_cast<uint32_t>(counts);
}

uint64_t Iwdg::expiry_cycle() const {
  if (!running_) return UINT64_MAX;
  if (window_violation_) return clock_.cycles;
  return reloaded_at_ + static_cast<uint64_t>(reload_value_ + 1) * cycles_per_count();
}

void Iwdg::reload() {
  // Window option: a reload while the counter is above WINR resets the MCU.
  if (winr_ < 0xFFF && counter() > winr_) window_violation_ = true;
  reload_value_ = rlr_;
  reloaded_at_ = clock_.cycles;
}

bool Iwdg::read_word(uint32_t off, uint32_t &v) {
  const uint64_t now = clock_.cycles;
  switch (off) {
    case 0x00: v = 0; return true;  // KR is write-only
    case 0x04: v = pr_; return true;
    case 0x08: v = rlr_; return true;
    case 0x0C:
      v = (now < pvu_until_ ? 1u : 0u) | (now < rvu_until_ ? 2u : 0u) | (now < wvu_until_ ? 4u : 0u);
      return true;
    case 0x10: v = winr_; return true;
    default: return false;
  }
}

bool Iwdg::write_word(uint32_t off, uint32_t v) {
  const uint64_t now = clock_.cycles;
  switch (off) {
    case 0x00:
      switch (v & 0xFFFFu) {
        case 0xCCCC:
          if (!running_) {
            running_ = true;
            reload_value_ = rlr_;
            reloaded_at_ = now;
          }
          break;
        case 0xAAAA:
          unlocked_ = false;
          if (running_) reload();
          break;
        case 0x5555: unlocked_ = true; break;
        default: unlocked_ = false; break;
      }
      return true;
    case 0x04:
      if (unlocked_) {
        pr_ = v & 7u;
        pvu_until_ = now + kUpdateCycles;
      }
      return true;
    case 0x08:
      if (unlocked_) {
        rlr_ = v & 0xFFFu;
        rvu_until_ = now + kUpdateCycles;
      }
      return true;
    case 0x0C: return true;  // SR is read-only
    case 0x10:
      if (unlocked_) {
        winr_ = v & 0xFFFu;
        wvu_until_ = now + kUpdateCycles;
        if (running_) reload();  // writing WINR reloads the counter
      }
      return true;
    default: return false;
  }
}

}  // namespace sf::emu
