// How each emulated foot streamed, judged from the frames it sent: FootState count, the
// longest gap between two of them, and frames that flag a fault or carry no valid data once
// the foot had been healthy (boot-time bring-up does not count). The run summary calls a foot
// degraded from this and its MCU counters; simulator truth is not involved.
#pragma once

#include <array>
#include <cstdint>

#include "sf/emu/foot_mcu.hpp"
#include "sf/protocol.hpp"

namespace sf::bench {

struct FootStreamStats {
  uint64_t state_frames = 0;
  uint64_t fault_frames = 0;    // a Fault_* bit set, after the first healthy frame
  uint64_t invalid_frames = 0;  // OrientationValid or WrenchValid 0, after the first healthy frame
  uint64_t max_gap_ns = 0;      // longest time between two FootState frames
  uint64_t last_ns = 0;
  bool healthy_once = false;
};

class FootHealth {
 public:
  FootHealth();
  // Every frame foot `leg` sent (others than its FootState are ignored).
  void on_frame(int leg, const sf::emu::CanFdFrame &frame);
  const FootStreamStats &leg(int l) const { return legs_[static_cast<size_t>(l)]; }
  // A gap longer than this (three 400 Hz periods and a tick) makes a foot degraded.
  static constexpr uint64_t kMaxGapNs = 10'000'000;

 private:
  std::array<FootStreamStats, sf::proto::kNumFeet> legs_{};
};

}  // namespace sf::bench
