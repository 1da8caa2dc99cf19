// The generated model: what the robot parameters promise is what MuJoCo simulates.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "sf/world/world.hpp"

namespace sf::world {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

World make_flat() {
  StartPose start;
  return World(default_model_path(), TerrainSpec{}, start);
}

TEST(Model, HasTwelveTorqueMotorsOfEightyNewtonMetresMappedByName) {
  World w = make_flat();
  const mjModel *m = w.model();
  ASSERT_EQ(m->nu, 12);
  for (const char *leg : kLegNames) {
    for (const char *joint : kJointNames) {
      const std::string name = std::string(leg) + "_" + joint;
      const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
      ASSERT_GE(a, 0) << name;
      EXPECT_EQ(m->actuator_trnid[2 * a], mj_name2id(m, mjOBJ_JOINT, name.c_str())) << name;
      EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -80.0);
      EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], 80.0);
    }
  }
}

TEST(Model, SensorizedFootWeighs314GramsWithTheSpecifiedAnkle) {
  World w = make_flat();
  const mjModel *m = w.model();
  for (const char *leg : kLegNames) {
    const std::string l = leg;
    // below the ankle: cross + sole part (the rest of the 314 g is fused into the shank)
    double mass = 0.0;
    for (const char *part : {"_ankle", "_sole"}) mass += m->body_mass[mj_name2id(m, mjOBJ_BODY, (l + part).c_str())];
    EXPECT_NEAR(mass, 0.030 + 0.184, 1e-9) << leg;
    const int pitch = mj_name2id(m, mjOBJ_JOINT, (l + "_ANKLE_PITCH").c_str());
    const int roll = mj_name2id(m, mjOBJ_JOINT, (l + "_ANKLE_ROLL").c_str());
    ASSERT_GE(pitch, 0);
    ASSERT_GE(roll, 0);
    EXPECT_NEAR(m->jnt_range[2 * pitch + 1], 25 * kDeg, 1e-9);
    EXPECT_NEAR(m->jnt_range[2 * roll + 1], 15 * kDeg, 1e-9);
    EXPECT_GT(m->jnt_stiffness[pitch], 0.0);
    EXPECT_GT(m->dof_damping[m->jnt_dofadr[roll]], 0.0);
    // pitch first (child of the shank), then roll (child of the pitch body)
    EXPECT_EQ(m->body_parentid[m->jnt_bodyid[roll]], m->jnt_bodyid[pitch]);
    const int sole = mj_name2id(m, mjOBJ_GEOM, (l + "_sole").c_str());
    EXPECT_NEAR(2 * m->geom_size[3 * sole], 0.100, 1e-12);
    EXPECT_NEAR(2 * m->geom_size[3 * sole + 1], 0.060, 1e-12);
  }
}

TEST(Model, RobotMassIsTheUrdfPlusFourFeet) {
  World w = make_flat();
  // Pinocchio gives 52.1 kg for the URDF; the point-foot geometry had no separate mass.
  EXPECT_NEAR(w.total_mass_kg(), 52.1 + 4 * 0.314, 0.1);
}

TEST(Model, PhysicsStepIsHalfAMillisecond) {
  World w = make_flat();
  EXPECT_EQ(w.timestep_ns(), 500'000u);
}

TEST(Model, ImuInFreeFallReadsNoSpecificForce) {
  StartPose start;
  start.clearance_m = 0.5;  // drops for ~0.3 s before touching the ground
  World w(default_model_path(), TerrainSpec{}, start);
  for (int i = 0; i < 20; ++i) w.step();
  for (int l = 0; l < kLegs; ++l) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(w.foot(l).sole_specific_force_mps2[i], 0.0, 0.05);
      EXPECT_NEAR(w.foot(l).shank_specific_force_mps2[i], 0.0, 0.05);
    }
  }
}

}  // namespace
}  // namespace sf::world
