// Velocity commands for the locomotion layer: a body-frame twist {vx, vy, wz} (x forward,
// y left, yaw rate about the world vertical) and whether the robot should walk or stand.
//
//   VelocityProfile  the scripted source (footd's `locomotion.profile`): timed segments,
//                    each ramping linearly from the value at its start time to its own
//                    target over `ramp_s`; before the first segment the robot stands still.
//   CommandShaper    what every source goes through before the gait sees it: clamped to the
//                    limits, then rate-limited (linear and yaw acceleration) tick by tick.
#pragma once

#include <string>
#include <vector>

namespace sf::host {

struct VelocityCommand {
  double vx_mps = 0.0;    // forward, in the yaw frame of the base
  double vy_mps = 0.0;    // left
  double wz_radps = 0.0;  // yaw rate
  bool walk = false;      // trot (true) or stand (false)
};

struct VelocityLimits {
  double vx_mps = 0.8;
  double vy_mps = 0.4;
  double wz_radps = 0.8;
  double lin_acc_mps2 = 1.0;    // rate limit of vx, vy
  double yaw_acc_radps2 = 2.0;  // rate limit of wz
};

struct VelocitySegment {
  double t_s = 0.0;     // start time (host time, s)
  double ramp_s = 0.0;  // linear ramp from the value at t_s to the target
  VelocityCommand target;
};

class VelocityProfile {
 public:
  VelocityProfile() = default;
  // Throws std::invalid_argument naming the segment when the times are not increasing or a
  // ramp is negative or longer than the gap to the next segment.
  explicit VelocityProfile(std::vector<VelocitySegment> segments);
  bool empty() const { return segments_.empty(); }
  // The scripted command at t_s (walk flag: the current segment's, from its start time).
  VelocityCommand at(double t_s) const;
  const std::vector<VelocitySegment> &segments() const { return segments_; }

 private:
  std::vector<VelocitySegment> segments_;
};

class CommandShaper {
 public:
  explicit CommandShaper(const VelocityLimits &limits = {}) : limits_(limits) {}
  // Clamps `wanted` to the limits and moves the output towards it by at most the rate
  // limits over dt_s. The walk flag passes through unchanged.
  const VelocityCommand &update(const VelocityCommand &wanted, double dt_s);
  const VelocityCommand &output() const { return out_; }
  // True when the last update had to clamp (out of the limits) a component.
  bool clamped() const { return clamped_; }
  void reset() { out_ = VelocityCommand{}; }
  const VelocityLimits &limits() const { return limits_; }

 private:
  VelocityLimits limits_;
  VelocityCommand out_;
  bool clamped_ = false;
};

}  // namespace sf::host
