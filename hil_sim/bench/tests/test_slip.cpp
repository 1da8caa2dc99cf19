// The slip detector on scripted rigid-body motion of a sole (no physics): what moves the
// contact patch over the surface is slip, what only turns the foot about the ankle or tips
// the sole about its contact edge is not (the latter is "sole not flat").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "slip.hpp"

namespace sf::bench {
namespace {

using sf::world::Quat;
using sf::world::Vec3;

constexpr double kDt = 0.0025;  // the bench's control tick
constexpr double kPi = 3.14159265358979323846;
constexpr double kAnkleHeightM = 0.06;  // ankle centre above the sole's bottom (anymal_sf.yaml)
constexpr double kHalfLengthM = 0.05;   // 100 mm sole
constexpr double kMu = 0.6;

Quat axis_angle(const Vec3 &axis, double angle) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s};
}
Vec3 rotate(const Quat &q, const Vec3 &v) {  // q v q*
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double r[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                       2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}

// A sole flat on the ground z = 0 at (x, y), ankle centre above, loaded with 130 N and a
// tangential force of `ratio` x that along x.
SoleSample flat_sole(double x, double y, double ratio = 0.3) {
  SoleSample s;
  s.in_contact = true;
  s.sole_pos_m = {x, y, kAnkleHeightM};
  s.contact_point_m = {x, y, 0.0};
  s.contact_force_n = {130.0 * ratio, 0.0, 130.0};
  return s;
}

// Runs `motion(k)` for ticks from t = kAnchorS on (the detector ignores the settling before).
SlipDetector run(int ticks, const std::function<SoleSample(int)> &motion) {
  SlipDetector d(kMu);
  for (int k = 0; k < ticks; ++k) d.update(SlipDetector::kAnchorS + k * kDt, kDt, 0, motion(k), 19.0);
  return d;
}

TEST(SlipDetector, LegTurningAboutTheAnkleIsNoSlip) {
  // The shank swings +-20 deg about the ankle; the sole (its own body below the joint) stays.
  const SlipDetector d = run(800, [](int) { return flat_sole(0.3, 0.1); });
  EXPECT_LT(d.foot(0).onset_s, 0.0);
  EXPECT_NEAR(d.foot(0).slide_max_m, 0.0, 1e-12);
  EXPECT_LT(d.foot(0).not_flat_onset_s, 0.0);
}

TEST(SlipDetector, SoleTippingAboutItsToeEdgeIsNotFlatNotSlip) {
  // Ankle at its stop: the sole turns with the shank about its front edge, 0 -> 30 deg (the
  // standard controller's front feet in Fig. 12). The ankle centre moves 4.6 cm, which a
  // detector of the sole body's motion counted as slip; the contact edge does not move.
  const Vec3 edge{0.3 + kHalfLengthM, 0.1, 0.0};
  const int ticks = 1200;
  auto tipped = [&](int k) {
    const double angle = 30.0 * kPi / 180.0 * k / (ticks - 1);
    const Quat q = axis_angle({0, 1, 0}, angle);  // heel up, about the toe edge (y)
    SoleSample s = flat_sole(0.3, 0.1, 0.45);
    const Vec3 r = rotate(q, {-kHalfLengthM, 0.0, kAnkleHeightM});
    s.sole_quat = q;
    s.sole_pos_m = {edge[0] + r[0], edge[1] + r[1], edge[2] + r[2]};
    if (k > 0) s.contact_point_m = edge;  // the load is on the edge once it tips
    s.ankle_at_stop = true;
    return s;
  };
  const SlipDetector d = run(ticks, tipped);
  const Vec3 a0 = tipped(0).sole_pos_m, a1 = tipped(ticks - 1).sole_pos_m;
  EXPECT_GT(std::hypot(a1[0] - a0[0], a1[2] - a0[2]), 0.04);  // the ankle centre moved
  EXPECT_LT(d.foot(0).onset_s, 0.0);
  EXPECT_LT(d.foot(0).slide_max_m, 0.001);  // the centre-to-edge shift of the first tick
  EXPECT_GT(d.foot(0).not_flat_onset_s, SlipDetector::kAnchorS);
  EXPECT_TRUE(d.foot(0).ankle_at_stop_at_not_flat);
  EXPECT_NEAR(d.foot(0).tilt_max_deg, 30.0, 0.01);
}

TEST(SlipDetector, SlidingAlongTheSurfaceIsSlip) {
  // 5 cm at 2 cm/s along x at the friction limit, flat: slip once 2 cm are covered.
  const SlipDetector d = run(1000, [](int k) { return flat_sole(0.3 + 0.02 * k * kDt, 0.1, kMu); });
  const FootSlip &f = d.foot(0);
  EXPECT_NEAR(f.onset_s, SlipDetector::kAnchorS + 1.0, 2 * kDt);
  EXPECT_NEAR(f.ratio_at_onset, kMu, 1e-9);
  EXPECT_NEAR(f.slide_max_m, 0.02 * 999 * kDt, 1e-9);
  EXPECT_NEAR(f.speed_mps, 0.02, 1e-9);
  EXPECT_NEAR(f.creep_m, 0.0, 1e-12);  // at the limit: not creep
  EXPECT_LT(f.not_flat_onset_s, 0.0);
}

TEST(SlipDetector, TheRatioAtSlipIsWhereTheSlideBegan) {
  // Still for 0.5 s, then sliding at 4 cm/s while the load shifts off the foot: the ratio
  // falls from the static limit (0.6) to 0.45 before the 2 cm are covered.
  const SlipDetector d = run(800, [](int k) {
    const int moving = std::max(0, k - 200);
    return flat_sole(0.3 + 0.04 * moving * kDt, 0.1, moving == 0 ? 0.3 : (moving < 20 ? kMu : 0.45));
  });
  const FootSlip &f = d.foot(0);
  EXPECT_NEAR(f.slide_start_s, SlipDetector::kAnchorS + 201 * kDt, 1e-9);
  EXPECT_NEAR(f.onset_s, SlipDetector::kAnchorS + 401 * kDt, 2 * kDt);
  EXPECT_NEAR(f.ratio_at_onset, kMu, 1e-9);
}

TEST(SlipDetector, SlidingBelowTheFrictionLimitIsCreep) {
  const SlipDetector d = run(400, [](int k) { return flat_sole(0.3, 0.1 + 0.01 * k * kDt, 0.4); });
  EXPECT_LT(d.foot(0).onset_s, 0.0);  // 1 cm: below the slip threshold
  EXPECT_NEAR(d.foot(0).creep_m, 0.01 * 399 * kDt, 1e-9);
  EXPECT_NEAR(d.foot(0).path_m, d.foot(0).creep_m, 1e-12);
}

TEST(SlipDetector, YawAboutTheContactIsNoSlip) {
  // The sole twists 20 deg about the normal through its contact point (torsion, no sliding).
  const SlipDetector d = run(400, [](int k) {
    SoleSample s = flat_sole(0.3, 0.1);
    s.sole_quat = axis_angle({0, 0, 1}, 0.35 * k / 399.0);
    return s;
  });
  EXPECT_NEAR(d.foot(0).slide_max_m, 0.0, 1e-12);
}

TEST(SlipDetector, ResidingOnARampingPlankIsNoSlipSlidingOnItIs) {
  // The plank turns about the valley line (world y through the origin) at 1 deg/s; a sole
  // resting on it turns with it, one sliding down it 3 cm slips.
  auto on_plank = [](int k, double down_m) {
    const double angle = (19.0 + k * kDt) * kPi / 180.0;
    const Quat q = axis_angle({0, 1, 0}, -angle);  // +x side rises
    const Vec3 along = rotate(q, {1, 0, 0}), normal = rotate(q, {0, 0, 1});
    const double u = 0.4 - down_m * k / 1599.0;
    SoleSample s;
    s.in_contact = true;
    s.surface_id = 1;
    s.surface_quat = q;
    s.sole_quat = q;
    s.contact_normal = normal;
    s.contact_point_m = {along[0] * u, along[1] * u, along[2] * u};
    s.sole_pos_m = {s.contact_point_m[0] + normal[0] * kAnkleHeightM, s.contact_point_m[1],
                    s.contact_point_m[2] + normal[2] * kAnkleHeightM};
    s.contact_force_n = {0.0, 0.0, 130.0};  // vertical: ratio tan(slope)
    return s;
  };
  const SlipDetector resting = run(1600, [&](int k) { return on_plank(k, 0.0); });
  EXPECT_NEAR(resting.foot(0).slide_max_m, 0.0, 1e-9);
  const SlipDetector sliding = run(1600, [&](int k) { return on_plank(k, 0.03); });
  EXPECT_NEAR(sliding.foot(0).slide_max_m, 0.03, 1e-6);
  EXPECT_GT(sliding.foot(0).onset_s, 0.0);
  EXPECT_NEAR(sliding.foot(0).ratio_at_onset, std::tan((19.0 + 1066 * kDt) * kPi / 180.0), 0.01);
}

TEST(SlipDetector, LiftedAndSetDownElsewhereIsNoSlip) {
  const SlipDetector d = run(400, [](int k) {
    SoleSample s = flat_sole(k < 200 ? 0.3 : 0.4, 0.1);
    s.in_contact = k < 150 || k >= 200;  // 125 ms swing
    return s;
  });
  EXPECT_NEAR(d.foot(0).slide_max_m, 0.0, 1e-12);
}

TEST(SlipDetector, SettlingBeforeTheAnchorIsIgnored) {
  SlipDetector d(kMu);
  for (int k = 0; k < 400; ++k) d.update(k * kDt, kDt, 0, flat_sole(0.3 + 0.1 * k * kDt, 0.1), 0.0);
  EXPECT_NEAR(d.foot(0).slide_max_m, 0.0, 1e-12);  // 10 cm, all before kAnchorS
}

}  // namespace
}  // namespace sf::bench
