// Gait timing: a trot (diagonal pairs LF+RH and RF+LH half a cycle apart) with a periodic
// contact schedule, started and stopped between two ticks.
//
// Cycle phase c = frac((t - t0) / period). Pair A (LF, RH) swings for c in [0, 1 - duty),
// pair B (RF, LH) for c in [0.5, 1.5 - duty) (mod 1); duty > 0.5 leaves two short
// four-feet windows per cycle in which the lifting pair is unloaded and the landing pair
// loaded. start(t) lifts pair A at t; request_stop(t) lets the swings in progress finish and
// keeps every foot in stance from then on (a smooth trot -> stand transition).
#pragma once

#include <array>

#include "sf/host/robot_params.h"

namespace sf::host {

struct GaitSettings {
  double period_s = 0.7;  // one full trot cycle (ANYmal-like)
  double duty = 0.65;     // stance fraction of each leg, in (0.5, 0.9]
};

struct LegSchedule {
  bool swing = false;
  double phase = 0.0;        // progress through the current swing or stance, [0, 1)
  double remaining_s = 0.0;  // until this swing / stance ends (stance: inf when standing)
  double duration_s = 0.0;   // of the current swing / stance (stance: inf when standing)
};

class TrotGait {
 public:
  explicit TrotGait(const GaitSettings &s = {});
  void start(double t_s);
  void request_stop(double t_s);
  // True from start() until the stop point (the swings have ended) has passed.
  bool walking(double t_s) const;
  LegSchedule leg(int leg, double t_s) const;
  double swing_duration_s() const { return (1.0 - s_.duty) * s_.period_s; }
  double stance_duration_s() const { return s_.duty * s_.period_s; }
  const GaitSettings &settings() const { return s_; }
  // Phase offset of a leg in the cycle (0 for LF, RH; 0.5 for RF, LH).
  static double offset(int leg);

 private:
  GaitSettings s_;
  bool started_ = false;
  double t0_ = 0.0;
  double stop_at_s_ = 0.0;  // +inf while walking
};

}  // namespace sf::host
