// Passive mode's premise: with the bench's PD hold the robot stands 5 s on flat ground and on
// the V planks (30/19 deg, pitch and roll) without falling, soles flat on the terrain.
#include <gtest/gtest.h>

#include <cmath>

#include "sf/world/pd_hold.hpp"

namespace sf::world {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Case {
  const char *name;
  TerrainType terrain;
  SlopeDirection direction;
  Posture posture;
};

double tilt_rad(const Quat &q) {  // angle between the base z axis and the world z axis
  const double zz = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  return std::acos(std::max(-1.0, std::min(1.0, zz)));
}

class Standing : public ::testing::TestWithParam<Case> {};

TEST_P(Standing, HoldsFiveSecondsOnAllFourSoles) {
  const Case &c = GetParam();
  TerrainSpec terrain;
  terrain.type = c.terrain;
  terrain.direction = c.direction;
  StartPose start;
  start.joints_rad = stance_joints(c.posture);
  World w(default_model_path(), terrain, start);
  const double z0 = w.base().pos_m[2];
  const PdGains gains;
  double min_z = z0, max_tilt = 0.0;
  while (w.time_ns() < 5'000'000'000ull) {
    w.set_joint_torques(pd_hold_torques(gains, start.joints_rad, w.joints()));
    w.step();
    min_z = std::min(min_z, w.base().pos_m[2]);
    max_tilt = std::max(max_tilt, tilt_rad(w.base().quat));
  }
  EXPECT_GT(min_z, z0 - 0.10) << "base sank: the robot fell or folded";
  EXPECT_LT(max_tilt, 25 * kDeg);
  double vertical_n = 0.0;
  for (int l = 0; l < kLegs; ++l) {
    const FootTruth f = w.foot(l);
    EXPECT_TRUE(f.in_contact) << kLegNames[l];
    // the ankle stays inside its range of motion (the stops are at 25 / 15 deg)
    EXPECT_LT(std::fabs(f.ankle_pitch_rad), 25.5 * kDeg) << kLegNames[l];
    EXPECT_LT(std::fabs(f.ankle_roll_rad), 15.5 * kDeg) << kLegNames[l];
    vertical_n += f.contact_force_n[2];
  }
  // still: the soles' contact forces (normal and friction, so on the V planks too) carry the
  // robot's weight; measured within 0.01 % at 5 s on all three terrains, asserted to 0.5 %
  // (was 25 % of the normal forces alone, which on a V are not the vertical load).
  EXPECT_NEAR(vertical_n, w.total_mass_kg() * 9.80665, 0.005 * w.total_mass_kg() * 9.80665);
}

INSTANTIATE_TEST_SUITE_P(Terrains, Standing,
                         ::testing::Values(Case{"flat", TerrainType::flat, SlopeDirection::pitch, Posture{}},
                                           Case{"v_planks_pitch", TerrainType::v_planks, SlopeDirection::pitch,
                                                Posture{0.6, 0.0, 0.5, 0.0, 0.0}},
                                           Case{"v_planks_roll", TerrainType::v_planks, SlopeDirection::roll,
                                                Posture{0.6, 0.0, 0.0, 0.2, 0.4}}),
                         [](const ::testing::TestParamInfo<Case> &p) { return std::string(p.param.name); });

}  // namespace
}  // namespace sf::world
