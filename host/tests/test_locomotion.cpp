// Locomotion layer: velocity profile and command shaping, trot timing, foothold closed
// forms and clamping, swing splines, and the walking controller's contact schedule and
// load ramps on the real robot model (no simulator).
#include <gtest/gtest.h>

#include <cmath>

#include "sf/host/gait.h"
#include "sf/host/swing.h"
#include "sf/host/velocity_command.h"
#include "sf/host/walking.h"

namespace sf::host {
namespace {

constexpr double kDt = 1.0 / 400.0;

VelocitySegment seg(double t, double ramp, double vx, double vy, double wz, bool walk = true) {
  VelocitySegment s;
  s.t_s = t;
  s.ramp_s = ramp;
  s.target = {vx, vy, wz, walk};
  return s;
}

TEST(VelocityProfile, RampsLinearlyBetweenSegmentsAndStandsBeforeTheFirst) {
  const VelocityProfile p({seg(1.0, 2.0, 0.4, 0.0, 0.0), seg(5.0, 1.0, 0.0, 0.2, -0.3, false)});
  EXPECT_FALSE(p.at(0.5).walk);
  EXPECT_EQ(p.at(0.5).vx_mps, 0.0);
  EXPECT_TRUE(p.at(1.0).walk);
  EXPECT_NEAR(p.at(2.0).vx_mps, 0.2, 1e-12);  // half-way up the ramp
  EXPECT_NEAR(p.at(4.0).vx_mps, 0.4, 1e-12);
  EXPECT_NEAR(p.at(5.5).vx_mps, 0.2, 1e-12);  // ramping from 0.4 to 0
  EXPECT_NEAR(p.at(5.5).vy_mps, 0.1, 1e-12);
  EXPECT_NEAR(p.at(5.5).wz_radps, -0.15, 1e-12);
  EXPECT_FALSE(p.at(5.5).walk);
  EXPECT_NEAR(p.at(100.0).wz_radps, -0.3, 1e-12);
}

TEST(VelocityProfile, RefusesUnorderedSegmentsAndOverlappingRamps) {
  EXPECT_THROW(VelocityProfile({seg(2.0, 0.0, 0, 0, 0), seg(1.0, 0.0, 0, 0, 0)}), std::invalid_argument);
  EXPECT_THROW(VelocityProfile({seg(1.0, 3.0, 0, 0, 0), seg(2.0, 0.0, 0, 0, 0)}), std::invalid_argument);
  EXPECT_THROW(VelocityProfile({seg(1.0, -1.0, 0, 0, 0)}), std::invalid_argument);
}

TEST(CommandShaper, ClampsToTheLimitsAndRateLimits) {
  VelocityLimits lim;
  lim.vx_mps = 0.5;
  lim.lin_acc_mps2 = 1.0;
  lim.yaw_acc_radps2 = 2.0;
  CommandShaper sh(lim);
  const VelocityCommand want{3.0, -0.1, 5.0, true};
  sh.update(want, 0.1);
  EXPECT_TRUE(sh.clamped());
  EXPECT_NEAR(sh.output().vx_mps, 0.1, 1e-12);  // 1 m/s^2 * 0.1 s
  EXPECT_NEAR(sh.output().vy_mps, -0.1, 1e-12);
  EXPECT_NEAR(sh.output().wz_radps, 0.2, 1e-12);
  for (int i = 0; i < 100; ++i) sh.update(want, 0.1);
  EXPECT_NEAR(sh.output().vx_mps, 0.5, 1e-12);  // clamped
  EXPECT_NEAR(sh.output().wz_radps, lim.wz_radps, 1e-12);
  EXPECT_TRUE(sh.output().walk);
  sh.update({0.2, 0.0, 0.0, true}, 0.0);  // no time: no change
  EXPECT_FALSE(sh.clamped());
  EXPECT_NEAR(sh.output().vx_mps, 0.5, 1e-12);
}

TEST(TrotGait, DiagonalPairsInPhaseAndDutyWithinOneTick) {
  GaitSettings gs;
  gs.period_s = 0.8;
  gs.duty = 0.6;
  TrotGait g(gs);
  g.start(1.0);
  std::array<int, kNumLegs> stance_ticks{};
  int four_stance = 0;
  const int ticks = static_cast<int>(std::lround(gs.period_s / kDt));
  for (int k = 0; k < ticks; ++k) {
    const double t = 1.0 + 2 * gs.period_s + k * kDt;  // a cycle well after the start
    std::array<bool, kNumLegs> sw{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      sw[leg] = g.leg(leg, t).swing;
      stance_ticks[leg] += sw[leg] ? 0 : 1;
    }
    EXPECT_EQ(sw[0], sw[3]) << t;       // LF with RH
    EXPECT_EQ(sw[1], sw[2]) << t;       // RF with LH
    EXPECT_FALSE(sw[0] && sw[1]) << t;  // never both pairs in the air
    four_stance += (!sw[0] && !sw[1]) ? 1 : 0;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_NEAR(stance_ticks[leg], gs.duty * ticks, 1.0) << leg;
  EXPECT_NEAR(four_stance, (2 * gs.duty - 1.0) * ticks, 2.0);
  EXPECT_TRUE(g.leg(0, 1.0).swing);  // pair A lifts at start
  EXPECT_FALSE(g.leg(1, 1.0).swing);
  EXPECT_NEAR(g.leg(0, 1.0 + 0.16).phase, 0.5, 1e-9);
  EXPECT_NEAR(g.leg(0, 1.0 + 0.16).remaining_s, 0.16, 1e-9);
}

TEST(TrotGait, StopLetsTheSwingsInProgressFinishThenStands) {
  TrotGait g(GaitSettings{0.8, 0.6});  // pair A swings [0, 0.32) s
  g.start(0.0);
  g.request_stop(0.1);
  EXPECT_TRUE(g.leg(0, 0.2).swing);  // still finishing its swing
  EXPECT_FALSE(g.leg(1, 0.2).swing);
  EXPECT_FALSE(g.leg(0, 0.33).swing);  // landed
  EXPECT_FALSE(g.leg(1, 0.45).swing);  // pair B never lifts
  EXPECT_FALSE(g.walking(0.33));
  EXPECT_TRUE(std::isinf(g.leg(1, 0.45).remaining_s));
  g.start(1.0);  // and trots again
  EXPECT_TRUE(g.leg(3, 1.0).swing);
  // A stop in a four-feet window ends the trot right away.
  TrotGait h(GaitSettings{0.8, 0.6});
  h.start(0.0);
  h.request_stop(0.35);
  EXPECT_FALSE(h.walking(0.35));
}

TEST(TrotGait, RefusesBadTiming) {
  EXPECT_THROW(TrotGait(GaitSettings{0.8, 0.5}), std::invalid_argument);
  EXPECT_THROW(TrotGait(GaitSettings{0.0, 0.6}), std::invalid_argument);
}

TEST(Foothold, RaibertClosedFormAndClamps) {
  FootholdSettings fs;
  fs.feedback_max_m = 0.1;
  fs.reach_max_m = 0.2;
  const Eigen::Vector3d hip(1.0, 2.0, 0.3);
  const double g = 9.81, h = 0.46, T = 0.48;
  // No feedback: half a stance ahead at the commanded speed.
  Eigen::Vector3d p = raibert_foothold(hip, {0.3, -0.1}, {0.3, -0.1}, T, h, g, fs);
  EXPECT_NEAR(p.x(), 1.0 + 0.5 * T * 0.3, 1e-12);
  EXPECT_NEAR(p.y(), 2.0 - 0.5 * T * 0.1, 1e-12);
  EXPECT_EQ(p.z(), 0.3);
  // Capture-point feedback sqrt(h/g) (v - v_cmd).
  p = raibert_foothold(hip, {0.0, 0.0}, {0.2, 0.0}, T, h, g, fs);
  EXPECT_NEAR(p.x(), 1.0 + std::sqrt(h / g) * 0.2, 1e-12);
  // Feedback clamped to 0.1 m.
  p = raibert_foothold(hip, {0.0, 0.0}, {0.0, 2.0}, T, h, g, fs);
  EXPECT_NEAR(p.y(), 2.1, 1e-12);
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  // Workspace: the whole step at most 0.2 m from the hip, direction kept.
  p = raibert_foothold(hip, {2.0, 0.0}, {2.0, 2.0}, T, h, g, fs);
  EXPECT_NEAR((p - hip).head<2>().norm(), 0.2, 1e-12);
  const Eigen::Vector2d expected = Eigen::Vector2d(0.5 * T * 2.0, 0.1).normalized() * 0.2;
  EXPECT_NEAR(p.x() - 1.0, expected.x(), 1e-12);
}

TEST(Swing, EndPointsApexAndContinuity) {
  SwingSettings st;
  st.apex_m = 0.1;
  st.liftoff_speed_mps = 0.3;
  st.touchdown_speed_mps = 0.15;
  const Eigen::Vector3d p0(0.0, 0.0, 0.0), p1(0.2, -0.05, 0.04);
  const double T = 0.32;
  const SwingSample a = swing_sample(p0, p1, 0.0, T, st);
  const SwingSample b = swing_sample(p0, p1, 1.0, T, st);
  EXPECT_LT((a.pos - p0).norm(), 1e-12);
  EXPECT_LT((b.pos - p1).norm(), 1e-12);
  EXPECT_LT(a.vel.head<2>().norm(), 1e-12);
  EXPECT_LT(b.vel.head<2>().norm(), 1e-12);
  EXPECT_NEAR(a.vel.z(), 0.3, 1e-12);    // lift-off speed
  EXPECT_NEAR(b.vel.z(), -0.15, 1e-12);  // touch-down speed
  const SwingSample mid = swing_sample(p0, p1, 0.5, T, st);
  EXPECT_NEAR(mid.pos.z(), 0.14, 1e-12);  // apex above the higher end
  EXPECT_NEAR(mid.vel.z(), 0.0, 1e-12);
  // Highest at mid-swing; position and velocity continuous (finite differences agree).
  const int n = 2000;
  double z_max = -1.0;
  SwingSample prev = a;
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const SwingSample c = swing_sample(p0, p1, s, T, st);
    z_max = std::max(z_max, c.pos.z());
    const double dt = T / n;
    EXPECT_LT((c.pos - prev.pos).norm(), 0.6 * dt * 5.0) << s;  // no jump
    EXPECT_LT((0.5 * (c.vel + prev.vel) * dt - (c.pos - prev.pos)).norm(), 1e-6) << s;
    EXPECT_LT((c.vel - prev.vel).norm(), 50.0 * dt) << s;  // velocity continuous
    prev = c;
  }
  EXPECT_NEAR(z_max, 0.14, 1e-9);
}

TEST(Swing, ApexIsLoweredUntilTheJointsStayWithinTheirShareOfTheDriveSpeed) {
  SwingSettings st;  // 0.1 m apex, 60 % of the drive speed, not below 4 cm
  // A leg whose foot moves 0.2 m/s per rad/s of each joint (a bent knee's lever, decoupled).
  const Eigen::Matrix3d jac = 0.2 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d limit = Eigen::Vector3d::Constant(7.5);
  const Eigen::Vector3d p0(0.0, 0.0, 0.0), p1(0.05, 0.0, 0.0);
  const auto peak_speed = [&](double apex_m, double T) {
    SwingSettings s = st;
    s.apex_m = apex_m;
    double w = 0.0;
    for (int k = 0; k <= 400; ++k)
      w = std::max(w, (swing_sample(p0, p1, k / 400.0, T, s).vel / 0.2).cwiseAbs().maxCoeff());
    return w;
  };
  // Slow swing: the full apex.
  EXPECT_DOUBLE_EQ(drive_limited_apex(jac, limit, p0, p1, 0.6, st), 0.1);
  // The default trot's 0.245 s: 0.1 m needs ~6 rad/s here (> 0.6 x 7.5), so the apex comes
  // down until it fits.
  const double T = 0.245;
  const double apex = drive_limited_apex(jac, limit, p0, p1, T, st);
  EXPECT_GT(peak_speed(0.1, T), 0.6 * 7.5);
  EXPECT_LT(apex, 0.1);
  EXPECT_GE(apex, st.min_apex_m);
  EXPECT_LT(peak_speed(apex, T), 0.6 * 7.5 * 1.01);   // within the share (sampled finer here)
  EXPECT_GT(peak_speed(apex + 0.002, T), 0.6 * 7.5);  // and no lower than needed
  // Far too fast for any apex: the minimum; a singular leg: the minimum too.
  EXPECT_DOUBLE_EQ(drive_limited_apex(jac, limit, p0, p1, 0.05, st), st.min_apex_m);
  EXPECT_DOUBLE_EQ(drive_limited_apex(Eigen::Matrix3d::Zero(), limit, p0, p1, T, st), st.min_apex_m);
}

// ANYmal standing still in its nominal stance, for a walking controller to take over.
class Walking : public ::testing::Test {
 protected:
  Walking() : model(load_robot_params(default_robot_params_path(), default_share_dir())) {
    model.update(model.standing_configuration(0.6, -1.2), VectorV::Zero());
  }
  RobotModel model;
  WalkingSettings ws;
};

// The walking controller on the real model, fed a kinematic trot (the feet sense contact
// exactly when the schedule says stance): contacts change with the schedule, bounds ramp.
TEST_F(Walking, ContactSetFollowsTheTrotWithLoadRamps) {
  ws.stumble_lag_m = 0.0;  // the model's feet stay where they are: every swing would stumble
  WalkingController w(ws, 5.0, 9.81);
  const double com_x0 = model.com_w().x();
  w.start(model, 0.0);
  const VelocityCommand cmd{0.3, 0.0, 0.0, true};
  TrotGait ref(ws.gait);
  ref.start(0.0);
  int contact_changes = 0;
  ContactMask last{true, true, true, true};
  for (int k = 0; k < 800; ++k) {
    const double t = k * kDt;
    std::array<bool, kNumLegs> sensed{};
    for (int leg = 0; leg < kNumLegs; ++leg) sensed[leg] = !ref.leg(leg, t).swing;
    const WalkingOutput &o = w.update(model, cmd, sensed, t);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (o.in_contact[leg] != last[leg]) ++contact_changes;
      if (o.in_contact[leg]) {
        EXPECT_GE(o.max_normal_force_n[leg], 5.0);
        EXPECT_LE(o.max_normal_force_n[leg], ws.full_load_n);
      } else {
        EXPECT_EQ(o.phase[leg], ref.leg(leg, t).swing ? LegPhase::kSwing : o.phase[leg]) << t << " " << leg;
      }
      last[leg] = o.in_contact[leg];
    }
    EXPECT_EQ(o.in_contact[0], o.in_contact[3]) << t;
    EXPECT_EQ(o.in_contact[1], o.in_contact[2]) << t;
    // A foot in its last unload_s of stance before a swing is bounded below full load.
    const LegSchedule s0 = ref.leg(0, t);
    if (!s0.swing && s0.remaining_s < 0.5 * ws.unload_s && ref.leg(0, t + ws.unload_s).swing && k > 200) {
      EXPECT_LT(o.max_normal_force_n[0], 5.0 + 0.6 * (ws.full_load_n - 5.0)) << t;
    }
  }
  EXPECT_GE(contact_changes, 8 * 2);  // two seconds of trot: every leg lifts and lands twice+
  EXPECT_GE(w.counters().steps, 8u);
  EXPECT_EQ(w.counters().late_touchdowns, 0u);
  // The reference moved forward at the command (0.3 m/s for 2 s, within the leash).
  EXPECT_GT(w.com_xy_ref().x() - com_x0, 0.1);
}

// Stand -> trot: a trot balances on its diagonals, which cross at the footholds' centre. With
// the CoM off that centre the trot waits while the reference moves the CoM over it (a robot
// that cannot follow starts after centre_timeout_s, counted); with the CoM there it starts at
// once, and the footholds are planned around the CoM.
TEST_F(Walking, ATrotStartsWithTheComOverTheFootholdsCentre) {
  VectorQ leaning = model.standing_configuration(0.6, -1.2);
  for (int leg = 0; leg < kNumLegs; ++leg) leaning(model.joint_v_index(leg, 1) + 1) += 0.3;  // feet swung back
  model.update(leaning, VectorV::Zero());
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) centre += model.leg(leg).ankle_pos_w.head<2>() / kNumLegs;
  ASSERT_GT((model.com_w().head<2>() - centre).norm(), 0.05);
  WalkingController w(ws, 5.0, 9.81);
  w.start(model, 0.0);
  const VelocityCommand walk{0.0, 0.0, 0.0, true};
  const std::array<bool, kNumLegs> all{true, true, true, true};
  const double d0 = (w.com_xy_ref() - centre).norm();
  double t = 0.0;
  for (; t < ws.centre_timeout_s - 0.1; t += kDt) w.update(model, walk, all, t);
  EXPECT_FALSE(w.walking(t));
  EXPECT_LT((w.com_xy_ref() - centre).norm(), d0 - 0.04);  // the reference moves over the centre
  for (; t < ws.centre_timeout_s + 0.1; t += kDt) w.update(model, walk, all, t);
  EXPECT_TRUE(w.walking(t));
  EXPECT_EQ(w.counters().centre_timeouts, 1u);

  // Centred: the trot starts in the first tick.
  model.update(model.standing_configuration(0.6, -1.2), VectorV::Zero());
  WalkingController centred(ws, 5.0, 9.81);
  centred.start(model, 0.0);
  centred.update(model, walk, all, 0.0);
  EXPECT_TRUE(centred.walking(0.0));
  EXPECT_EQ(centred.counters().centre_timeouts, 0u);
}

// The CoM height reference: from where the stand left the CoM above the terrain plane (the
// feet's plane: level here) to height_m once a trot starts, at height_rate_mps, and back to the
// stand's when the trot has ended.
TEST_F(Walking, TheComHeightMovesToTheWalkingHeightWhileTrottingAtItsRate) {
  ws.height_m = 0.35;      // the model's stance here has its CoM 0.42 m above the ankles
  ws.stumble_lag_m = 0.0;  // the model's feet stay where they are: every swing would stumble
  WalkingController w(ws, 5.0, 9.81);
  w.start(model, 0.0);
  double feet_z = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) feet_z += model.leg(leg).ankle_pos_w.z() / kNumLegs;
  const double stand_m = model.com_w().z() - feet_z;
  ASSERT_GT(std::abs(stand_m - ws.height_m), 0.02);  // far enough to see the ramp
  const std::array<bool, kNumLegs> all{true, true, true, true};
  const double ramp_s = std::abs(stand_m - ws.height_m) / ws.height_rate_mps;
  double h = w.update(model, VelocityCommand{0.0, 0.0, 0.0, false}, all, 0.0).ref.com_pos_w.z() - feet_z;
  EXPECT_NEAR(h, stand_m, 1e-9);  // no jump at the take-over
  // Runs the controller from tick k0 for duration_s on cmd, checking the rate; returns the
  // next tick and leaves the last height in `h`.
  const auto run = [&](int k0, double duration_s, const VelocityCommand &cmd) {
    int k = k0;
    for (; k * kDt < k0 * kDt + duration_s; ++k) {
      const double next = w.update(model, cmd, all, k * kDt).ref.com_pos_w.z() - feet_z;
      EXPECT_LE(std::abs(next - h), ws.height_rate_mps * kDt + 1e-12) << k;
      h = next;
    }
    return k;
  };
  int k = run(1, 0.5, VelocityCommand{0.0, 0.0, 0.0, false});
  EXPECT_NEAR(h, stand_m, 1e-9);  // standing: the stand's height
  k = run(k, 0.5 * ramp_s, VelocityCommand{0.0, 0.0, 0.0, true});
  EXPECT_TRUE(w.walking(k * kDt));
  EXPECT_GT(std::abs(h - ws.height_m), 0.25 * std::abs(stand_m - ws.height_m));  // on its way, not jumped
  k = run(k, 0.5 * ramp_s + 0.5, VelocityCommand{0.0, 0.0, 0.0, true});
  EXPECT_NEAR(h, ws.height_m, 1e-9);
  run(k, ramp_s + 1.5, VelocityCommand{0.0, 0.0, 0.0, false});  // the trot ends, the robot rises
  EXPECT_NEAR(h, stand_m, 1e-9);
}

// Early touch-downs: the feet sense the ground from 70 % of their swing on. A foot that lands
// inside its scheduled swing stands, fully loadable, until its next scheduled swing (it was
// unloaded at once and held at lambda_min, measured in the sewer tube).
TEST_F(Walking, AnEarlyTouchDownStandsUntilTheNextScheduledSwing) {
  WalkingController w(ws, 5.0, 9.81);
  w.start(model, 0.0);
  const VelocityCommand cmd{0.0, 0.0, 0.0, true};
  TrotGait ref(ws.gait);
  ref.start(0.0);
  std::array<double, kNumLegs> landed_t_s{-1.0, -1.0, -1.0, -1.0};
  int early_checked = 0;
  for (int k = 0; k < 800; ++k) {
    const double t = k * kDt;
    std::array<bool, kNumLegs> sensed{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegSchedule s = ref.leg(leg, t);
      sensed[leg] = !s.swing || s.phase > 0.7;
    }
    const WalkingOutput &o = w.update(model, cmd, sensed, t);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!o.in_contact[leg]) {
        landed_t_s[leg] = -1.0;
        continue;
      }
      if (landed_t_s[leg] < 0.0) landed_t_s[leg] = t;
      const LegSchedule s = ref.leg(leg, t);
      if (s.swing && t - landed_t_s[leg] > ws.load_s + kDt && k > 100) {  // landed early, loaded
        EXPECT_DOUBLE_EQ(o.max_normal_force_n[leg], ws.full_load_n) << t << " " << leg;
        ++early_checked;
      }
    }
  }
  EXPECT_GT(w.counters().early_touchdowns, 8u);
  EXPECT_GT(early_checked, 50);
}

// Late touch-down: a swing foot that finds no ground where the terrain estimate put it (it
// steps down off a 15 cm block, the blocks walk's step, its planned foothold touchdown_lead_m
// below the block's top) keeps going down over its foothold at late_speed_mps until it senses
// the ground, and reaches that step: late_max_m is more than the step below the foothold.
// Without ground it stops at late_max_m.
struct LateReach {
  double late_t0_s = -1.0, landed_t_s = -1.0;
  double down_m = 0.0, vel_z_mps = 0.0;  // below where it went late, at the last late tick
};

// LF trots in place and senses no ground after its first swing until its reference is
// ground_below_m below where it went late (a negative value: never).
LateReach late_reach(const RobotModel &model, WalkingSettings ws, double ground_below_m) {
  ws.stumble_lag_m = 0.0;  // the model's feet stay where they are
  WalkingController w(ws, 5.0, 9.81);
  w.start(model, 0.0);
  const VelocityCommand cmd{0.0, 0.0, 0.0, true};
  TrotGait ref(ws.gait);
  ref.start(0.0);
  LateReach r;
  Eigen::Vector3d late_from = Eigen::Vector3d::Zero();
  bool lf_swung = false, ground_reached = false;
  for (int k = 0; k < 800 && r.landed_t_s < 0.0; ++k) {
    const double t = k * kDt;
    std::array<bool, kNumLegs> sensed{};
    for (int leg = 0; leg < kNumLegs; ++leg) sensed[leg] = !ref.leg(leg, t).swing;
    sensed[0] = lf_swung ? ground_reached : !ref.leg(0, t).swing;
    const WalkingOutput &o = w.update(model, cmd, sensed, t);
    lf_swung = lf_swung || o.phase[0] == LegPhase::kSwing;
    if (o.phase[0] == LegPhase::kLate && r.late_t0_s < 0.0) {
      r.late_t0_s = t;
      late_from = o.ref.foot_pos_w[0];
    }
    if (r.late_t0_s >= 0.0 && o.phase[0] == LegPhase::kLate) {
      r.down_m = late_from.z() - o.ref.foot_pos_w[0].z();
      r.vel_z_mps = o.ref.foot_vel_w[0].z();
      EXPECT_NEAR(r.down_m, std::min(ws.late_speed_mps * (t - r.late_t0_s), ws.late_max_m), 1e-9) << t;
      EXPECT_NEAR((o.ref.foot_pos_w[0] - late_from).head<2>().norm(), 0.0, 1e-9) << t;  // over its foothold
      ground_reached = ground_below_m >= 0.0 && r.down_m >= ground_below_m - 1e-9;
    }
    if (r.late_t0_s >= 0.0 && o.phase[0] == LegPhase::kStance) r.landed_t_s = t;
  }
  EXPECT_EQ(w.counters().late_touchdowns, 1u);
  return r;
}

TEST_F(Walking, ALateTouchDownReachesDownAStepUntilItSensesTheGround) {
  const double step_below_foothold_m = 0.15 - ws.touchdown_lead_m;
  ASSERT_GT(ws.late_max_m, step_below_foothold_m);
  const LateReach r = late_reach(model, ws, step_below_foothold_m);
  ASSERT_GE(r.late_t0_s, 0.0) << "LF never went late";
  ASSERT_GE(r.landed_t_s, 0.0) << "LF never reached the step's foot";
  // It senses the ground on the tick after its reference got there and stands from then.
  const double reach_s = step_below_foothold_m / ws.late_speed_mps;
  EXPECT_GE(r.landed_t_s - r.late_t0_s, reach_s);
  EXPECT_LE(r.landed_t_s - r.late_t0_s, reach_s + 2.0 * kDt + 1e-9);
  EXPECT_DOUBLE_EQ(r.vel_z_mps, -ws.late_speed_mps);  // still going down when it landed

  const LateReach none = late_reach(model, ws, -1.0);  // no ground within reach
  ASSERT_GE(none.late_t0_s, 0.0);
  EXPECT_LT(none.landed_t_s, 0.0);
  EXPECT_NEAR(none.down_m, ws.late_max_m, 1e-9);
  EXPECT_EQ(none.vel_z_mps, 0.0);
}

// Slip from the contact/slip estimator's p_slip: a one-tick spike is no slip; p_slip above
// the threshold for slip_confirm_s is one slip event (contact damping raised from the stance
// feet's to the slip's for slip_hold_s).
TEST_F(Walking, SlipIsASustainedSlipProbabilityNotASpike) {
  ws.contact_damping_per_s = 20.0;
  ws.slip_damping_per_s = 80.0;
  WalkingController w(ws, 5.0, 9.81);
  w.start(model, 0.0);
  const VelocityCommand stand{0.0, 0.0, 0.0, false};
  FootSensing feet;
  feet.contact = {true, true, true, true};
  double damped_s = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double t = k * kDt;
    feet.p_slip[1] = (k == 100) ? 0.99 : 0.0;                 // RF: one tick
    feet.p_slip[2] = (k >= 200 && k < 200 + 20) ? 0.9 : 0.0;  // LH: 50 ms
    const WalkingOutput &o = w.update(model, stand, feet, t);
    EXPECT_EQ(o.contact_damping_per_s[1], 20.0) << t;
    if (o.contact_damping_per_s[2] == 80.0) damped_s += kDt;
    EXPECT_TRUE(o.contact_damping_per_s[2] == 20.0 || o.contact_damping_per_s[2] == 80.0) << t;
  }
  EXPECT_EQ(w.counters().slips, 1u);
  EXPECT_NEAR(damped_s, ws.slip_hold_s, 2 * kDt);
}

// Lost foothold: a loaded stance foot the WBC gives more than contact_lost_min_n that senses
// itself free for contact_lost_s leaves the contact set and reaches down from where it is
// until it senses the ground again, even if the WBC's answer to the missing foot drops its
// force for a tick meanwhile; a foot that cannot tell (no usable wrench: neither contact nor
// free) stays a contact, and so does a free foot the others relieve (given less).
TEST_F(Walking, AStanceFootThatSensesItselfFreeReachesDownForTheGround) {
  ws.contact_lost_s = 0.02;
  WalkingController w(ws, 5.0, 9.81);
  w.start(model, 0.0);
  const VelocityCommand stand{0.0, 0.0, 0.0, false};
  FootSensing feet;
  feet.contact = {true, true, true, true};
  feet.commanded_n = {120.0, 120.0, 120.0, 0.5 * ws.contact_lost_min_n};
  const Eigen::Vector3d lf0 = model.leg(0).ankle_pos_w;
  double lost_at_s = -1.0;
  for (int k = 0; k < 200; ++k) {
    const double t = k * kDt;
    feet.contact[0] = k < 40 || k >= 120;  // LF: free from 0.1 s, finds the ground at 0.3 s
    feet.free[0] = !feet.contact[0];
    feet.commanded_n[0] = k == 44 ? 5.0 : 120.0;  // 10 ms into it: one tick at lambda_min (5 N)
    feet.contact[1] = k < 40;                     // RF: cannot tell from 0.1 s on (e.g. a saturated F/T)
    feet.contact[3] = k < 40;                     // RH: free from 0.1 s on, but relieved by the others
    feet.free[3] = !feet.contact[3];
    const WalkingOutput &o = w.update(model, stand, feet, t);
    EXPECT_TRUE(o.in_contact[1]) << t;
    EXPECT_TRUE(o.in_contact[3]) << t;
    if (!o.in_contact[0] && lost_at_s < 0.0) lost_at_s = t;
    if (k > 50 && k < 120) {
      EXPECT_FALSE(o.in_contact[0]) << t;
      EXPECT_EQ(o.phase[0], LegPhase::kLate) << t;
      EXPECT_LT(o.ref.foot_pos_w[0].z(), lf0.z() - 0.5 * ws.late_speed_mps * (t - lost_at_s)) << t;  // reaching down
      EXPECT_NEAR((o.ref.foot_pos_w[0] - lf0).head<2>().norm(), 0.0, 1e-9) << t;
    }
    if (k > 120) {
      EXPECT_TRUE(o.in_contact[0]) << t;
    }
  }
  EXPECT_NEAR(lost_at_s, 0.1 + ws.contact_lost_s, 1.5 * kDt);
  EXPECT_EQ(w.counters().contact_losses, 1u);
  EXPECT_EQ(w.counters().late_touchdowns, 0u);
}

// Stumble: a swinging foot held back along its step (here the model's feet stay where they
// are, as a toe caught on a step's face would, and never sense the ground) is pulled back and
// up over stumble_retract_s, stumble_raise_m on its first stumble and twice that on its
// second, then swings again from there to a foothold at least stumble_reach_m past where it
// was caught; after stumble_max_retries it reaches down like a late touch-down.
TEST_F(Walking, ASwingFootHeldBackIsPulledUpAndSwingsOnPastWhereItWasCaught) {
  WalkingController w(ws, 5.0, 9.81);
  w.start(model, 0.0);
  const VelocityCommand cmd{0.3, 0.0, 0.0, true};
  const Eigen::Vector3d lf0 = model.leg(0).ankle_pos_w;
  std::array<double, 3> top_z{-1e9, -1e9, -1e9};  // LF's highest reference before / in each retraction
  uint64_t lf_stumbles = 0;
  double retract_end_s = -1.0;
  Eigen::Vector3d retracted = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_ref = Eigen::Vector3d::Zero();
  for (int k = 0; k < 800; ++k) {
    const double t = k * kDt;
    std::array<bool, kNumLegs> sensed{};
    for (int leg = 0; leg < kNumLegs; ++leg) sensed[leg] = w.phase(leg) == LegPhase::kStance;
    const uint64_t before = w.counters().stumbles;
    const LegPhase lf_before = w.phase(0);
    const WalkingOutput &o = w.update(model, cmd, sensed, t);
    if (w.counters().stumbles > before && lf_before != LegPhase::kStance && o.ref.foot_pos_w[0] == lf0) {
      ++lf_stumbles;
      retract_end_s = t + ws.stumble_retract_s;
    }
    if (lf_stumbles > 0 && std::abs(t - retract_end_s) < 0.5 * kDt) retracted = o.ref.foot_pos_w[0];
    if (o.phase[0] != LegPhase::kStance) {
      top_z[std::min<uint64_t>(lf_stumbles, 2)] =
          std::max(top_z[std::min<uint64_t>(lf_stumbles, 2)], o.ref.foot_pos_w[0].z() - lf0.z());
    }
    last_ref = o.ref.foot_pos_w[0];
  }
  EXPECT_EQ(lf_stumbles, 2u);
  EXPECT_EQ(w.counters().stumbles, 4u);  // LF and its diagonal partner RH, twice each
  EXPECT_EQ(w.counters().steps, 2u);     // the other pair waits for them
  EXPECT_EQ(w.phase(0), LegPhase::kLate);
  // Pulled back along the step (here +x) and up, each retraction above the last.
  EXPECT_NEAR(retracted.z() - lf0.z(), 2 * ws.stumble_raise_m, 1e-6);
  EXPECT_NEAR((retracted - lf0).head<2>().norm(), ws.stumble_back_m, 1e-6);
  EXPECT_LT(retracted.x(), lf0.x());
  EXPECT_GT(top_z[1], ws.stumble_raise_m - 1e-6);
  EXPECT_GT(top_z[2], 2 * ws.stumble_raise_m - 1e-6);
  // Reaching down past where it was caught.
  EXPECT_GE(last_ref.x() - lf0.x(), ws.stumble_reach_m - 1e-6);
  EXPECT_LT(last_ref.z(), lf0.z() + 2 * ws.stumble_raise_m);
}

TEST(Swing, StraightMoveIsMinimumJerkBetweenItsEnds) {
  const Eigen::Vector3d p0(0.1, -0.2, 0.3), p1(0.08, -0.2, 0.45);
  const SwingSample a = straight_move(p0, p1, 0.0, 0.12), b = straight_move(p0, p1, 1.0, 0.12);
  EXPECT_TRUE(a.pos.isApprox(p0) && b.pos.isApprox(p1));
  EXPECT_LT(a.vel.norm() + b.vel.norm() + a.acc.norm() + b.acc.norm(), 1e-12);
  const SwingSample mid = straight_move(p0, p1, 0.5, 0.12);
  EXPECT_TRUE(mid.pos.isApprox(0.5 * (p0 + p1)));
  EXPECT_NEAR(mid.vel.norm(), 1.875 * (p1 - p0).norm() / 0.12, 1e-9);  // the quintic's peak speed
}

}  // namespace
}  // namespace sf::host
