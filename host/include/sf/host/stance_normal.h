// The surface normal under one stance foot, as the terrain-aware WBC uses it: the sole's
// sensed normal (its drift-corrected z axis) low-passed on the unit sphere over the stance.
//
// Why: the WBC points each stance foot's force along its sensed normal (eq. 7-11), and the
// sole on its passive ankle turns with the force it carries. On a round stone the two close
// a loop through the sole's rocking: measured on the stones (seed 1, terrain-aware,
// standing), two feet rocked 8-21 deg at ~10 Hz, the normal they sensed swung by 10 deg and
// the measured normal force by 60-180 N, while the standard controller's feet (plane
// normal) stood still on the same stones. The surface under a foot does not change within a
// stance at that rate; the filter keeps the slow part (a plank tilting at 1 deg/s lags by
// tau x 1 deg/s).
// A stance starts with the sole settling onto the surface: its sensed normal then passes
// through for settle_s, and the low-pass starts from there (measured trotting on the V planks,
// terrain-aware, seed 1, against each stance's second half: 17 deg off at touch-down, 6 deg
// 50 ms later, 2.4 deg at 100 ms; a filter started at touch-down was still 9 deg off at 100 ms).
#pragma once

#include <Eigen/Core>

namespace sf::host {

class StanceNormalFilter {
 public:
  // time_constant_s 0 passes every sample through.
  explicit StanceNormalFilter(double time_constant_s = 0.0, double settle_s = 0.0);

  // The foot left the ground or its normal is unusable: the next sample starts afresh.
  void reset() {
    initialised_ = false;
    stance_s_ = 0.0;
  }
  // One sample of the sensed normal (unit, W) dt_s after the previous one; returns the
  // filtered normal (unit, W).
  const Eigen::Vector3d &update(const Eigen::Vector3d &sensed_w, double dt_s);

  double time_constant_s() const { return time_constant_s_; }
  double settle_s() const { return settle_s_; }
  bool initialised() const { return initialised_; }
  const Eigen::Vector3d &normal_w() const { return normal_w_; }

 private:
  double time_constant_s_ = 0.0;
  double settle_s_ = 0.0;
  bool initialised_ = false;
  double stance_s_ = 0.0;  // since the first sample after a reset
  Eigen::Vector3d normal_w_ = Eigen::Vector3d::UnitZ();
};

}  // namespace sf::host
