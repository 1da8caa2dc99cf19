#include "sf/host/command_guard.h"

namespace sf::host {

const char *command_mode_name(CommandMode m) {
  switch (m) {
    case CommandMode::kTorque: return "torque";
    case CommandMode::kHold: return "hold";
    default: return "damping";
  }
}

const GuardedCommand &CommandGuard::filter(bool solve_ok, const std::array<double, kNumJoints> &torque_nm) {
  if (solve_ok) {
    fail_streak_ = 0;
    ++good_streak_;
    last_good_ = torque_nm;
    have_good_ = true;
    // Leaving damping needs a run of good solves, so a controller that fails every other
    // tick does not toggle the drives between damping and torque.
    if (out_.mode != CommandMode::kDamping || good_streak_ >= s_.recover_ticks || counters_.damping_entries == 0) {
      out_.mode = CommandMode::kTorque;
      out_.torque_nm = torque_nm;
      return out_;
    }
  } else {
    ++counters_.failed_solves;
    good_streak_ = 0;
    ++fail_streak_;
    if (have_good_ && out_.mode != CommandMode::kDamping && fail_streak_ <= s_.hold_ticks) {
      out_.mode = CommandMode::kHold;
      out_.torque_nm = last_good_;
      ++counters_.held_ticks;
      return out_;
    }
  }
  if (out_.mode != CommandMode::kDamping || counters_.damping_ticks == 0) ++counters_.damping_entries;
  out_.mode = CommandMode::kDamping;
  out_.torque_nm.fill(0.0);
  ++counters_.damping_ticks;
  return out_;
}

}  // namespace sf::host
