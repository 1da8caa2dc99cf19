// The control loop allocates nothing: model terms, plane fit, drift correction, all three
// HQP levels and the torques, in both modes, with contact-set changes and the slack phase
// (and the relaxed hierarchy solved on priority 0's slack ticks).
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.h"
#include "sf/host/walking.h"
#include "bench_server.h"
#include "sf/frame.h"
#include "sf/host/command_guard.h"
#include "sf/host/foot_driver.h"
#include "sf/host/robot_bus.h"
#include "sf/host/base_estimator.h"
#include "sf/host/contact_estimator.h"
#include "sf/host/wbc.h"

namespace sf::host {
namespace {

using test::alloc_count;
using test::AllocScope;

TEST(NoAlloc, CounterSeesAllocations) {
  // The counter itself works (else the zero below would prove nothing).
  const std::size_t before = alloc_count();
  {
    AllocScope scope;
    std::vector<double> v(100);
    v[0] = 1.0;
    Eigen::MatrixXd m = Eigen::MatrixXd::Random(40, 40);
    EXPECT_NE(m(0, 0), 2.0);
  }
  EXPECT_GE(alloc_count() - before, 2u);
}

TEST(NoAlloc, ControlTickAllocatesNothing) {
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  WbcSettings s;
  s.relax_contact_motion = true;  // the strict HQP every tick, the relaxed one on its slack ticks
  WholeBodyController wbc(model, s);
  DriftCorrector drift;
  const VectorQ q0 = model.standing_configuration(0.6, -1.2);
  model.update(q0, VectorV::Zero());
  WbcReference ref;
  ref.com_pos_w = model.com_w();
  ref.base_quat_wb = Eigen::Quaterniond(model.r_wb());
  for (int leg = 0; leg < kNumLegs; ++leg) ref.foot_pos_w[leg] = model.leg(leg).ankle_pos_w;
  ContactInput ci;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ci.sensed_normal_w[leg] = Eigen::Vector3d(0.0, leg % 2 ? 0.3 : -0.5, 1.0).normalized();
    ci.sensed_normal_valid[leg] = true;
  }
  WbcOutput out;
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  ASSERT_TRUE(wbc.update(q0, VectorV::Zero(), ci, ref, out));  // warm-up outside the scope

  int solved = 0, slack_phases = 0, relaxed = 0;
  const std::size_t before = alloc_count();
  {
    AllocScope scope;
    for (int tick = 0; tick < 400; ++tick) {
      VectorQ q = q0;
      VectorV v;
      for (int i = 0; i < kNv; ++i) v(i) = 0.2 * g(rng);
      for (int i = 7; i < kNq; ++i) q(i) += 0.02 * g(rng);
      wbc.set_mode(tick % 100 < 50 ? ControllerMode::kTerrainAware : ControllerMode::kStandard);
      ci.in_contact = {true, true, true, tick % 40 >= 20 ? false : true};
      ref.com_acc_w.z() = tick % 7 == 0 ? -30.0 : 0.0;                    // an infeasible ask now and then
      ci.contact_damping_per_s = per_leg(tick % 11 == 0 ? 2000.0 : 0.0);  // ... and one of priority 0
      const Eigen::Quaterniond q_ws(model.leg(0).r_ws);
      const DriftResult dr = drift.update(q_ws, q_ws);
      solved += wbc.update(q, v, ci, ref, out) ? 1 : 0;
      slack_phases += wbc.hqp().report(0).phase == HqpPhase::kSlack || wbc.hqp().report(1).phase == HqpPhase::kSlack;
      relaxed += out.contact_motion_relaxed ? 1 : 0;
      EXPECT_TRUE(dr.q_wf.coeffs().allFinite());
    }
  }
  EXPECT_EQ(alloc_count() - before, 0u) << "heap allocations in the control loop";
  EXPECT_EQ(solved, 400);
  EXPECT_GT(slack_phases, 0) << "the slack phase was exercised too";
  EXPECT_GT(relaxed, 0) << "the relaxed hierarchy was exercised too";
}

// Walking: the shaper, the profile, the walking controller (trot schedule, footholds,
// swing splines, load bounds) and the WBC with a contact set that changes every phase.
TEST(NoAlloc, WalkingTickAllocatesNothing) {
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  WbcSettings s;
  WholeBodyController wbc(model, s);
  const VectorQ q0 = model.standing_configuration(0.6, -1.2);
  model.update(q0, VectorV::Zero());
  WalkingSettings ws;
  WalkingController walking(ws, s.lambda_min_n, 9.81);
  walking.start(model, 0.0);
  std::vector<VelocitySegment> segs(2);
  segs[0].t_s = 0.1;
  segs[0].target = {0.3, 0.0, 0.2, true};
  segs[1].t_s = 0.8;
  segs[1].ramp_s = 0.1;
  segs[1].target = {0.0, 0.1, 0.0, false};
  const VelocityProfile profile(std::move(segs));
  CommandShaper shaper;
  TrotGait truth(ws.gait);
  truth.start(0.1);
  ContactInput ci;
  WbcOutput out;
  int solved = 0, changes = 0;
  ContactMask last = ci.in_contact;
  const std::size_t before = alloc_count();
  {
    AllocScope scope;
    for (int tick = 0; tick < 400; ++tick) {
      const double t = tick / 400.0;
      model.update(q0, VectorV::Zero());
      std::array<bool, kNumLegs> sensed{};
      for (int leg = 0; leg < kNumLegs; ++leg) sensed[leg] = !truth.leg(leg, t).swing;
      const WalkingOutput &w = walking.update(model, shaper.update(profile.at(t), 1.0 / 400.0), sensed, t);
      ci.in_contact = w.in_contact;
      ci.max_normal_force_n = w.max_normal_force_n;
      ci.contact_damping_per_s = w.contact_damping_per_s;
      changes += ci.in_contact != last ? 1 : 0;
      last = ci.in_contact;
      solved += wbc.update(q0, VectorV::Zero(), ci, w.ref, out) ? 1 : 0;
    }
  }
  EXPECT_EQ(alloc_count() - before, 0u) << "heap allocations in the walking loop";
  EXPECT_EQ(solved, 400);
  EXPECT_GT(changes, 4) << "the contact set changed with the gait";
}

TEST(NoAlloc, BusTrafficOfATickAllocatesNothing) {
  // The I/O half of a footd tick: four FootState frames decoded (E2E + range checks), the
  // validity check, the guard, torque commands and LockstepDone encoded and sent, hints.
  test::BenchServer foot_srv("", "foot_bus.sock");
  test::BenchServer robot_srv(foot_srv.dir(), "robot_bus.sock");
  auto foot_link = open_bench(foot_srv.path());
  auto robot_link = open_bench(robot_srv.path());
  foot_srv.accept_client();
  robot_srv.accept_client();
  FootDriver feet(*foot_link, FootDriverSettings{});
  RobotBus robot(*robot_link);
  CommandGuard guard(GuardSettings{});
  std::array<CanFrame, kNumLegs> frames;
  const sf_msg_info_t *info = sf_msg_find(0x021);
  ASSERT_NE(info, nullptr);
  double values[SF_MSG_MAX_SIGNALS] = {};
  for (int i = 0; i < info->signal_count; ++i) {
    if (std::strcmp(info->signals[i].name, "SoleQuat_W") == 0) values[i] = 1.0;
  }
  std::array<double, kNumJoints> tau{};
  const std::size_t before = alloc_count();
  {
    AllocScope scope;
    for (int tick = 0; tick < 200; ++tick) {
      for (int leg = 0; leg < kNumLegs; ++leg) {
        CanFrame &f = frames[static_cast<size_t>(leg)];
        f.id = 0x021 + static_cast<uint32_t>(leg);
        const int len = sf_frame_encode(f.id, values, static_cast<uint8_t>(tick), f.data.data(), 64);
        f.len = static_cast<uint8_t>(len);
        feet.handle(f, static_cast<uint64_t>(tick) * 2500);
      }
      feet.check_validity(static_cast<uint64_t>(tick) * 2500);
      tau[0] = tick;
      const GuardedCommand &cmd = guard.filter(tick % 50 != 0, tau);
      robot.send_torques(static_cast<uint32_t>(tick), cmd.torque_nm, cmd.damping());
      robot.send_done(static_cast<uint32_t>(tick));
      feet.contact_hint(
          {ContactHintValue::kStance, ContactHintValue::kStance, ContactHintValue::kStance, ContactHintValue::kStance});
      // The bench side drains its sockets (outside the counted code would be cleaner, but
      // recv() does not allocate either).
      canfd_frame k{};
      while (::recv(robot_srv.conn(), &k, sizeof k, MSG_DONTWAIT) > 0) {
      }
      while (::recv(foot_srv.conn(), &k, sizeof k, MSG_DONTWAIT) > 0) {
      }
    }
  }
  EXPECT_EQ(alloc_count() - before, 0u) << "heap allocations in the bus half of the loop";
  EXPECT_EQ(feet.foot(3).frames, 200u);
  EXPECT_TRUE(feet.foot(0).valid);
  EXPECT_EQ(robot_link->stats().tx_frames, 200u * 5u);
}

TEST(NoAlloc, StateEstimationTickAllocatesNothing) {
  // Leg kinematics, both contact HMMs and the InEKF (propagation, corrections, a contact
  // leaving and rejoining, a gated slide, bad IMU samples): zero allocations.
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  RobotState state;
  const VectorQ q0 = model.standing_configuration(0.6, -1.2);
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j)
      state.joint_pos_rad[static_cast<size_t>(leg * 3 + j)] = q0(model.joint_v_index(leg, j) + 1);
  BaseEstimator filter;
  std::array<LegContactEstimator, kNumLegs> sensed, kinematic;
  std::array<LegMeasurement, kNumLegs> legs;
  BodyLegKinematics body;
  ImuSample imu;
  imu.accel_mps2 = Eigen::Vector3d(0, 0, 9.80665);
  model.body_kinematics(state, body);  // warm-up outside the scope
  double t = 0.0;
  const std::size_t before = alloc_count();
  {
    AllocScope scope;
    for (int tick = 0; tick < 400; ++tick) {
      t += 0.0025;
      model.body_kinematics(state, body);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        ContactEvidence e;
        e.force_valid = e.foot_valid = true;
        const bool lifted = leg == 1 && tick > 200 && tick < 250;  // RF lifts off and sets down
        e.force_normal_n = lifted ? 0.0 : 120.0;
        e.foot_pos_w.z() = lifted ? 0.002 * (tick - 200) : 0.0;
        e.foot_vel_w.z() = lifted ? 0.8 : 0.0;
        const LegContact &c = sensed[static_cast<size_t>(leg)].update(e);
        kinematic[static_cast<size_t>(leg)].update(e);
        LegMeasurement &m = legs[static_cast<size_t>(leg)];
        // LH's kinematics jump 5 cm at tick 300 (a slide its contact estimate missed): gated
        m.ankle_pos_b =
            body.ankle_pos_b[static_cast<size_t>(leg)] + Eigen::Vector3d(leg == 2 && tick > 300 ? 0.05 : 0.0, 0.0, 0.0);
        m.valid = true;
        m.contact = c.state != LegContactState::kSwing;
        m.slipping = c.state == LegContactState::kSlip;
      }
      ImuSample s = imu;
      if (tick == 100) s.gyro_radps.x() = std::nan("");
      if (tick == 101) s.saturated = true;
      filter.propagate(s, t, legs);
      filter.correct(legs);
      (void)filter.estimate();
    }
  }
  EXPECT_EQ(alloc_count() - before, 0u);
  EXPECT_TRUE(filter.initialised());
  EXPECT_GT(filter.counters().contacts_removed, 0u);
  EXPECT_GT(filter.counters().gated, 0u);
}

}  // namespace
}  // namespace sf::host
