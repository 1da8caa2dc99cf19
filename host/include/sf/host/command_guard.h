// What happens when the WBC has no answer: a failed or infeasible solve holds the last good
// torques for a bounded number of ticks, then the joints go to the drives' damping mode
// until the controller has solved again for `recover_ticks` ticks in a row. Counted.
#pragma once

#include <array>
#include <cstdint>

#include "sf/host/robot_params.h"

namespace sf::host {

enum class CommandMode { kTorque, kHold, kDamping };
const char *command_mode_name(CommandMode m);

struct GuardSettings {
  int hold_ticks = 10;     // 25 ms at 400 Hz
  int recover_ticks = 40;  // 100 ms of good solves before leaving damping
};

struct GuardedCommand {
  CommandMode mode = CommandMode::kDamping;  // nothing good yet: damp
  std::array<double, kNumJoints> torque_nm{};
  bool damping() const { return mode == CommandMode::kDamping; }
};

struct GuardCounters {
  uint64_t failed_solves = 0;
  uint64_t held_ticks = 0;
  uint64_t damping_ticks = 0;
  uint64_t damping_entries = 0;
};

class CommandGuard {
 public:
  explicit CommandGuard(const GuardSettings &s) : s_(s) {}
  const GuardedCommand &filter(bool solve_ok, const std::array<double, kNumJoints> &torque_nm);
  const GuardCounters &counters() const { return counters_; }
  CommandMode mode() const { return out_.mode; }

 private:
  GuardSettings s_;
  GuardCounters counters_;
  GuardedCommand out_;
  std::array<double, kNumJoints> last_good_{};
  bool have_good_ = false;
  int fail_streak_ = 0;
  int good_streak_ = 0;
};

}  // namespace sf::host
