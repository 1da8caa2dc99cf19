// The WBC's joint-limit rows (priority 0): joint ranges and the drives' velocity limits from
// the URDF, as joint-acceleration bounds over a short horizon. The closed-form bounds, the
// rows present only near a limit, and a leg driven hard out of its range held inside it
// (position and velocity) while the same run without the rows leaves it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sf/host/wbc.h"

namespace sf::host {
namespace {

using Eigen::Vector3d;

RobotParams params() { return load_robot_params(default_robot_params_path(), default_share_dir()); }

constexpr double kDt_s = 0.0025;  // one control tick

struct Limits : ::testing::Test {
  Limits() : model(params()) {}
  RobotModel model;
};

TEST_F(Limits, RangesAndVelocityLimitsComeFromTheUrdf) {
  const JointLimits &l = model.joint_limits();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t haa = static_cast<size_t>(leg * kJointsPerLeg);
    const bool left = leg == 0 || leg == 2;  // LF, LH
    // anymal_c_simple_description: HAA [-0.72, 0.49] on the left legs, mirrored on the right.
    EXPECT_NEAR(l.lower_rad[haa], left ? -0.72 : -0.49, 1e-12);
    EXPECT_NEAR(l.upper_rad[haa], left ? 0.49 : 0.72, 1e-12);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const size_t k = haa + static_cast<size_t>(j);
      EXPECT_NEAR(l.velocity_radps[k], 7.5, 1e-12);
      EXPECT_NEAR(l.effort_nm[k], 80.0, 1e-12);
      if (j > 0) {
        EXPECT_NEAR(l.upper_rad[k], 3.0 * M_PI, 1e-9);
      }
    }
  }
}

TEST_F(Limits, BoundsAreClosedFormAndOnlyNearALimitBecomeRows) {
  VectorQ q = model.standing_configuration(0.6, -1.2);
  VectorV v = VectorV::Zero();
  const int lf_haa = model.joint_v_index(0, 0), lf_kfe = model.joint_v_index(0, 2);
  const JointLimits &l = model.joint_limits();
  q(lf_haa + 1) = l.upper_rad[0] - 0.01;  // 0.01 rad below the top of its range
  v(lf_haa) = 1.0;                        // and moving up at 1 rad/s
  v(lf_kfe) = 7.0;                        // KFE near its drive's 7.5 rad/s
  model.update(q, v);
  JointLimitSettings s;
  JointAccelerationBounds b;
  joint_acceleration_bounds(model, s, b);
  const double hp = s.position_horizon_s, hv = s.velocity_horizon_s;
  EXPECT_NEAR(b.upper[0], (0.01 - 2.0 * hp * 1.0) / (hp * hp), 1e-9);  // brake: -19 rad/s^2
  EXPECT_LT(b.upper[0], 0.0);
  EXPECT_NEAR(b.upper[2], (7.5 - 7.0) / hv, 1e-9);  // 50 rad/s^2 left to the velocity limit
  for (int k = 0; k < kNumJoints; ++k) EXPECT_LE(b.lower[static_cast<size_t>(k)], b.upper[static_cast<size_t>(k)]);
  // Past its range and still moving out, the velocity bound wins (no infeasible pair).
  // (up_p < lo_v: d / hp^2 > vmax / hv at rest, d > 7.5 rad with the defaults)
  q(lf_haa + 1) = l.upper_rad[0] + 8.0;
  v(lf_haa) = 0.0;
  model.update(q, v);
  joint_acceleration_bounds(model, s, b);
  EXPECT_NEAR(b.upper[0], -7.5 / hv, 1e-9);
  EXPECT_NEAR(b.lower[0], b.upper[0], 1e-9);
  // Standing still in the middle of the ranges: only the HAA joints (range 1.2 rad) are near
  // enough for a row; HFE/KFE (+-3 pi) and the velocities are far from theirs.
  model.update(model.standing_configuration(0.6, -1.2), VectorV::Zero());
  joint_acceleration_bounds(model, s, b);
  const ContactMask in_air{false, false, false, false}, standing{true, true, true, true};
  EXPECT_EQ(joint_limit_rows(b, s, in_air), 2 * kNumLegs);
  // Stance legs get none (their joints move with the base), a swing leg its own two.
  EXPECT_EQ(joint_limit_rows(b, s, standing), 0);
  EXPECT_EQ(joint_limit_rows(b, s, ContactMask{true, false, true, true}), 2);
  s.enabled = false;
  EXPECT_EQ(joint_limit_rows(b, s, in_air), 0);
}

// The legs in the air, each foot pulled 1 m outwards and down by the swing task (PD 400/40):
// the joints run into their ranges and past the drives' velocity limit unless the rows hold
// them. Joint states integrated from the WBC's accelerations, tick by tick (base held).
struct Excursion {
  double max_range_violation_rad = 0.0;  // beyond [lower, upper], over all joints and ticks
  double max_speed_over_limit_radps = 0.0;
  bool all_solved = true;
};

Excursion drive_legs_outwards(RobotModel &model, bool limits_on) {
  WbcSettings s;
  s.joint_limits.enabled = limits_on;
  WholeBodyController wbc(model, s);
  VectorQ q = model.standing_configuration(0.6, -1.2);
  VectorV v = VectorV::Zero();
  q(2) += 0.5;  // base well above the ground: no foot touches anything
  model.update(q, v);
  WbcReference ref;
  ref.com_pos_w = model.com_w();
  ref.base_quat_wb = Eigen::Quaterniond(model.r_wb());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double side = (leg == 0 || leg == 2) ? 1.0 : -1.0;
    ref.foot_pos_w[static_cast<size_t>(leg)] = model.leg(leg).ankle_pos_w + Vector3d(0.0, side * 1.0, -0.3);
  }
  ContactInput ci;
  ci.in_contact = {false, false, false, false};
  const JointLimits &l = model.joint_limits();
  Excursion e;
  WbcOutput out;
  for (int tick = 0; tick < 400; ++tick) {
    if (!wbc.update(q, v, ci, ref, out)) {
      e.all_solved = false;
      break;
    }
    for (int k = 0; k < kNumJoints; ++k) {
      const size_t i = static_cast<size_t>(k);
      const int iv = model.joint_v_index(k / kJointsPerLeg, k % kJointsPerLeg);
      // The step the bounds are written for: v' = v + qdd dt, q' = q + v dt + qdd dt^2 / 2.
      const double qdd = out.x(iv);
      q(iv + 1) += v(iv) * kDt_s + 0.5 * qdd * kDt_s * kDt_s;
      v(iv) += qdd * kDt_s;
      e.max_range_violation_rad =
          std::max({e.max_range_violation_rad, q(iv + 1) - l.upper_rad[i], l.lower_rad[i] - q(iv + 1)});
      e.max_speed_over_limit_radps = std::max(e.max_speed_over_limit_radps, std::abs(v(iv)) - l.velocity_radps[i]);
    }
  }
  return e;
}

TEST_F(Limits, LegsDrivenOutOfTheirRangesAreHeldInsideWithTheRows) {
  const Excursion without = drive_legs_outwards(model, false);
  ASSERT_TRUE(without.all_solved);
  // Without the rows the task takes the joints out of their ranges and past the drives' speed.
  EXPECT_GT(without.max_range_violation_rad, 0.05);
  EXPECT_GT(without.max_speed_over_limit_radps, 1.0);
  const Excursion with = drive_legs_outwards(model, true);
  ASSERT_TRUE(with.all_solved);
  EXPECT_LT(with.max_range_violation_rad, 1e-6);
  EXPECT_LT(with.max_speed_over_limit_radps, 1e-6);
}

}  // namespace
}  // namespace sf::host
