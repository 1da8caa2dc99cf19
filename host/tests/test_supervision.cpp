// Command guard (hold, then damping, then recovery) and the standing controller's references.
#include <gtest/gtest.h>

#include "sf/host/command_guard.h"
#include "sf/host/standing.h"

namespace sf::host {
namespace {

std::array<double, kNumJoints> torques(double v) {
  std::array<double, kNumJoints> t{};
  t.fill(v);
  return t;
}

TEST(CommandGuard, HoldsLastGoodThenDampsThenRecovers) {
  CommandGuard g(GuardSettings{3, 5});
  EXPECT_EQ(g.filter(true, torques(1.0)).mode, CommandMode::kTorque);
  EXPECT_EQ(g.filter(true, torques(2.0)).torque_nm[0], 2.0);
  for (int i = 0; i < 3; ++i) {
    const GuardedCommand &c = g.filter(false, torques(99.0));
    EXPECT_EQ(c.mode, CommandMode::kHold);
    EXPECT_EQ(c.torque_nm[5], 2.0) << "last good command held";
  }
  EXPECT_EQ(g.filter(false, torques(99.0)).mode, CommandMode::kDamping);
  EXPECT_EQ(g.counters().damping_entries, 1u);
  // Good again, but damping is left only after 5 good ticks in a row.
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(g.filter(true, torques(3.0)).damping()) << i;
  g.filter(false, torques(0.0));  // breaks the streak
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(g.filter(true, torques(3.0)).damping());
  const GuardedCommand &back = g.filter(true, torques(3.0));
  EXPECT_EQ(back.mode, CommandMode::kTorque);
  EXPECT_EQ(back.torque_nm[11], 3.0);
  EXPECT_EQ(g.counters().failed_solves, 5u);
  EXPECT_EQ(g.counters().held_ticks, 3u);
  EXPECT_EQ(g.counters().damping_entries, 1u);
  EXPECT_EQ(g.counters().damping_ticks, 10u);
}

TEST(CommandGuard, NoGoodSolveYetMeansDamping) {
  CommandGuard g(GuardSettings{10, 5});
  const GuardedCommand &c = g.filter(false, torques(5.0));
  EXPECT_TRUE(c.damping());
  EXPECT_EQ(c.torque_nm[0], 0.0);
}

struct StandingFixture : ::testing::Test {
  StandingFixture() : model(load_robot_params(default_robot_params_path(), default_share_dir())) {
    // Crouched start: knees bent further than the standing pose.
    model.update(model.standing_configuration(1.0, -2.0), VectorV::Zero());
  }
  RobotModel model;
};

TEST_F(StandingFixture, StandUpProfileIsSmoothAndEndsAtTheTarget) {
  StandingSettings s;
  s.height_m = 0.45;
  s.stand_up_duration_s = 2.0;
  StandingController sc(s);
  sc.start(model, 10.0);
  const WbcReference r0 = sc.reference(10.0);
  EXPECT_LT((r0.com_pos_w - model.com_w()).norm(), 1e-12);
  EXPECT_LT(r0.com_vel_w.norm(), 1e-12);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) centre += model.leg(leg).ankle_pos_w / 4.0;
  // Target: the start CoM's x, y (the start pose is held) at the commanded height.
  const WbcReference r1 = sc.reference(12.5);
  const Eigen::Vector3d target(model.com_w().x(), model.com_w().y(), centre.z() + 0.45);
  EXPECT_LT((r1.com_pos_w - target).norm(), 1e-12);
  EXPECT_LT(r1.com_vel_w.norm(), 1e-12);
  EXPECT_TRUE(sc.settled(12.0));
  // Velocity and acceleration are the derivatives of the position (central differences).
  const double h = 1e-5;
  const WbcReference a = sc.reference(10.7 - h), b = sc.reference(10.7), c = sc.reference(10.7 + h);
  EXPECT_LT(((c.com_pos_w - a.com_pos_w) / (2 * h) - b.com_vel_w).norm(), 1e-6);
  EXPECT_LT(((c.com_vel_w - a.com_vel_w) / (2 * h) - b.com_acc_w).norm(), 1e-5);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LT((b.foot_pos_w[leg] - model.leg(leg).ankle_pos_w).norm(), 1e-12);
  }
}

TEST_F(StandingFixture, CommandedPoseIsReachedWithOrientation) {
  StandingController sc(StandingSettings{});
  sc.start(model, 0.0);
  BasePoseCommand cmd;
  cmd.height_m = 0.42;
  cmd.pitch_rad = 0.1;
  cmd.com_offset_xy_m = Eigen::Vector2d(0.02, -0.01);
  sc.command(cmd, 3.0);
  const WbcReference r = sc.reference(6.0);
  EXPECT_NEAR(Eigen::AngleAxisd(r.base_quat_wb).angle(), 0.1, 1e-9);
  const WbcReference mid = sc.reference(4.0);
  EXPECT_GT(mid.base_angvel_w.norm(), 0.0);
  EXPECT_LT(r.base_angvel_w.norm(), 1e-12);
}

TEST_F(StandingFixture, WbcSolvesEveryTickOfTheStandUp) {
  StandingController sc(StandingSettings{});
  sc.start(model, 0.0);
  WholeBodyController wbc(model, WbcSettings{});
  const VectorQ q = model.standing_configuration(1.0, -2.0);
  ContactInput ci;
  WbcOutput out;
  for (int tick = 0; tick <= 800; tick += 20) {
    ASSERT_TRUE(wbc.update(q, VectorV::Zero(), ci, sc.reference(tick / 400.0), out)) << tick;
  }
}

}  // namespace
}  // namespace sf::host
