// The contact/slip HMM on synthetic sequences: latency of touch-down, lift-off and slip.
#include <gtest/gtest.h>

#include <random>

#include "sf/host/contact_estimator.h"

namespace sf::host {
namespace {

ContactEvidence evidence(double force_n, bool flag, double speed_mps, double height_m) {
  ContactEvidence e;
  e.force_valid = true;
  e.force_normal_n = force_n;
  e.flag_valid = true;
  e.flag_stance = flag;
  e.expected_valid = true;
  e.expected_stance = true;
  e.foot_valid = true;
  e.foot_pos_w = Eigen::Vector3d(0, 0, height_m);
  e.foot_vel_w = Eigen::Vector3d(speed_mps, 0, 0);
  return e;
}

// Ticks until the estimator reports `want` (-1: never within `max`).
int latency(LegContactEstimator &c, const ContactEvidence &e, LegContactState want, int max = 200) {
  for (int k = 0; k < max; ++k)
    if (c.update(e).state == want) return k;
  return -1;
}

TEST(ContactEstimator, TouchDownAndLiftOffWithinAFewTicks) {
  for (ContactVariant v : {ContactVariant::kFootSensor, ContactVariant::kKinematicsOnly}) {
    SCOPED_TRACE(contact_variant_name(v));
    LegContactEstimator c(v);
    // In the air: falling slowly onto the ground, no force.
    EXPECT_EQ(latency(c, evidence(0.0, false, 0.3, 0.05), LegContactState::kSwing), 0);
    for (int k = 0; k < 100; ++k) c.update(evidence(0.0, false, 0.3, 0.05));
    const int td = latency(c, evidence(150.0, true, 0.0, 0.0), LegContactState::kStance);
    EXPECT_GE(td, 0);
    EXPECT_LE(td, v == ContactVariant::kFootSensor ? 2 : 4);
    for (int k = 0; k < 100; ++k) c.update(evidence(150.0, true, 0.0, 0.0));
    EXPECT_GT(c.output().p_contact, 0.99);
    const int lo = latency(c, evidence(0.0, false, 0.3, 0.03), LegContactState::kSwing);
    EXPECT_GE(lo, 0);
    EXPECT_LE(lo, 4);
  }
}

TEST(ContactEstimator, SlipIsDetectedUnderLoadAndEndsWhenTheFootStops) {
  LegContactEstimator c(ContactVariant::kFootSensor);
  for (int k = 0; k < 100; ++k) c.update(evidence(150.0, true, 0.0, 0.0));
  ASSERT_EQ(c.output().state, LegContactState::kStance);
  const int onset = latency(c, evidence(150.0, true, 0.15, 0.0), LegContactState::kSlip);
  EXPECT_GE(onset, 0);
  EXPECT_LE(onset, 10);
  EXPECT_GT(c.output().p_contact, 0.99);  // a slipping foot is still in contact
  const int end = latency(c, evidence(150.0, true, 0.0, 0.0), LegContactState::kStance);
  EXPECT_GE(end, 0);
  EXPECT_LE(end, 10);
}

TEST(ContactEstimator, NoisyStanceStaysStanceAndTheForceMattersMoreThanThePrior) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  LegContactEstimator c(ContactVariant::kFootSensor);
  int wrong = 0;
  for (int k = 0; k < 4000; ++k) {
    ContactEvidence e = evidence(120.0 + 10.0 * n(rng), true, std::abs(0.008 * n(rng)), 0.002 * n(rng));
    if (c.update(e).state != LegContactState::kStance && k > 10) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
  // Expected in stance by the controller, but unloaded and in the air: swing (a hind foot
  // on the V planks at the start).
  LegContactEstimator air(ContactVariant::kFootSensor);
  EXPECT_EQ(latency(air, evidence(0.0, false, 0.0, 0.1), LegContactState::kSwing), 0);
  for (int k = 0; k < 400; ++k) air.update(evidence(0.0, false, 0.0, 0.1));
  EXPECT_EQ(air.output().state, LegContactState::kSwing);
}

TEST(ContactEstimator, MissingOrNonFiniteEvidenceKeepsThePrediction) {
  LegContactEstimator c(ContactVariant::kKinematicsOnly);
  for (int k = 0; k < 100; ++k) c.update(evidence(150.0, true, 0.0, 0.0));
  ContactEvidence none;
  for (int k = 0; k < 20; ++k) c.update(none);
  EXPECT_EQ(c.output().state, LegContactState::kStance);
  ContactEvidence bad = evidence(std::nan(""), true, 0.0, 0.0);
  c.update(bad);
  EXPECT_TRUE(std::isfinite(c.output().p_contact));
}

// The slip evidence's velocity: an error of the base velocity (every foot alike) and a foot
// still counted in contact while it lifts (alone) are no slip of a standing foot; a foot
// sliding alone is.
TEST(ContactEstimator, SlipVelocityIsAgainstTheGroundTheOtherFeetStandOn) {
  using V = Eigen::Vector3d;
  const std::array<bool, 4> stance{true, true, true, true};
  const V base_error(0.08, -0.03, 0.0);
  const std::array<V, 4> drifting{base_error, base_error, base_error, base_error};
  for (std::size_t foot = 0; foot < 4; ++foot) {
    EXPECT_LT(velocity_against_ground(foot, drifting, stance).norm(), 1e-12);
  }
  const std::array<V, 4> lifting{V::Zero(), V::Zero(), V::Zero(), V(0.1, 0.0, 0.4)};
  for (std::size_t foot = 0; foot < 3; ++foot) {
    EXPECT_LT(velocity_against_ground(foot, lifting, stance).norm(), 1e-12);
  }
  EXPECT_NEAR(velocity_against_ground(3, lifting, stance).norm(), V(0.1, 0.0, 0.4).norm(), 1e-12);
  // A trot's diagonal pair: the sliding foot and its partner see the slide against each other,
  // but the partner's own velocity in W (near zero) is the smaller and it stays standing.
  const std::array<bool, 4> diagonal{true, false, false, true};
  const std::array<V, 4> sliding{V(0.3, 0.0, 0.0), V(5, 5, 5), V(5, 5, 5), V(0.01, 0.0, 0.0)};
  EXPECT_NEAR(velocity_against_ground(0, sliding, diagonal).x(), 0.29, 1e-12);
  EXPECT_NEAR(velocity_against_ground(3, sliding, diagonal).x(), 0.01, 1e-12);
}

}  // namespace
}  // namespace sf::host
