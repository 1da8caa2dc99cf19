// estimator.update_us_median / _p99: one tick of the contact-aided InEKF (IMU propagation of
// the 27-state covariance + four leg-kinematics corrections); contact.update_us_median: the
// contact/slip HMM of four legs in both variants; control.tick_us_median / _p99: the compute
// of a whole footd tick on the robot's own sensors: decoding the tick's frames (JointState x4,
// TorsoImu, FootState x4), leg kinematics, both contact estimates, the filter, the model
// terms and the WBC (everything but the socket I/O and the logs), with control.wbc_us_median,
// the WBC alone in the same run, next to it. ANYmal standing on the V planks with noisy
// sensors (seeded), 5000 ticks after 200 untimed.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "perf_report.h"
#include "sf/host/base_estimator.h"
#include "sf/host/contact_estimator.h"
#include "sf/host/message_codec.h"
#include "sf/protocol.hpp"
#include "wbc_bench_scenario.h"

namespace {

using namespace sf::host;
using namespace sf::host::bench;
using Clock = std::chrono::steady_clock;
using perf::emit;
using perf::percentile;

double us_since(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

}  // namespace

int main() {
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  const Scenario sc = v_planks(model);
  WholeBodyController wbc(model, WbcSettings{});
  const Eigen::Isometry3d imu = model.frame_in_base("imu_link");
  BaseEstimatorSettings fs;
  fs.r_bi = imu.linear();
  fs.p_bi = imu.translation();
  BaseEstimator filter(fs);
  std::array<LegContactEstimator, kNumLegs> sensed, kinematic;
  for (auto &k : kinematic) k = LegContactEstimator(ContactVariant::kKinematicsOnly);

  // The robot's sensors for the nominal stance: joints, the IMU of a still base, the feet.
  RobotState state;
  state.base_quat_wb = Eigen::Quaterniond(model.r_wb());
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (int j = 0; j < kJointsPerLeg; ++j)
      state.joint_pos_rad[static_cast<size_t>(leg * 3 + j)] = sc.q0(model.joint_v_index(leg, j) + 1);
  const Eigen::Vector3d f_still = (model.r_wb() * fs.r_bi).transpose() * Eigen::Vector3d(0, 0, 9.80665);
  std::mt19937 rng(77);
  std::normal_distribution<double> g(0.0, 1.0);
  FrameEncoder enc;
  FrameDecoder dec;
  namespace proto = sf::proto;
  std::array<CanFrame, 9> frames;
  std::array<LegMeasurement, kNumLegs> legs;
  BodyLegKinematics body;
  WbcOutput out;
  VectorQ q;
  VectorV v;
  std::vector<double> est_us, contact_us, tick_us, wbc_us;
  const int warmup = 200, n = 5000;
  double t_s = 0.0;
  int failures = 0;
  for (int k = 0; k < warmup + n; ++k) {
    // This tick's frames, encoded outside the timing (the bench's side).
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const uint32_t node = proto::foot_node(leg);
      proto::JointState js;
      js.tick = static_cast<uint32_t>(k);
      js.position_haa = state.joint_pos_rad[static_cast<size_t>(leg * 3)] + 1e-4 * g(rng);
      js.position_hfe = state.joint_pos_rad[static_cast<size_t>(leg * 3 + 1)] + 1e-4 * g(rng);
      js.position_kfe = state.joint_pos_rad[static_cast<size_t>(leg * 3 + 2)] + 1e-4 * g(rng);
      double vals[SF_MSG_MAX_SIGNALS] = {};
      js.to_values(vals);
      enc.encode(proto::JointState::id(node), vals, frames[static_cast<size_t>(leg)]);
      proto::FootState fs_msg;
      fs_msg.sample_time_us = static_cast<uint32_t>(k * 2500);
      fs_msg.sole_quat_w = 1.0;
      fs_msg.force_z = 130.0 + g(rng);
      fs_msg.contact = proto::Contact::kStance;
      double fv[SF_MSG_MAX_SIGNALS] = {};
      fs_msg.to_values(fv);
      enc.encode(proto::FootState::id(node), fv, frames[static_cast<size_t>(5 + leg)]);
    }
    proto::TorsoImu imu_msg;
    imu_msg.tick = static_cast<uint32_t>(k);
    imu_msg.ang_rate_x = 0.003 * g(rng);
    imu_msg.spec_force_z = f_still.z();
    double iv[SF_MSG_MAX_SIGNALS] = {};
    imu_msg.to_values(iv);
    enc.encode(proto::TorsoImu::kId, iv, frames[4]);
    t_s += 0.0025;

    const auto t0 = Clock::now();
    double dv[SF_MSG_MAX_SIGNALS];
    for (const CanFrame &f : frames) dec.decode(f, dv);
    model.body_kinematics(state, body);
    ImuSample s;
    s.accel_mps2 = f_still + 0.01 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    s.gyro_radps = 0.003 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      legs[static_cast<size_t>(leg)].ankle_pos_b = body.ankle_pos_b[static_cast<size_t>(leg)];
      legs[static_cast<size_t>(leg)].valid = true;
    }
    const auto tc = Clock::now();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      ContactEvidence e;
      e.force_valid = e.flag_valid = e.expected_valid = e.expected_stance = e.flag_stance = e.foot_valid = true;
      e.force_normal_n = 130.0;
      e.foot_vel_w = 0.005 * Eigen::Vector3d(g(rng), g(rng), g(rng));
      const LegContact &c = sensed[static_cast<size_t>(leg)].update(e);
      kinematic[static_cast<size_t>(leg)].update(e);
      legs[static_cast<size_t>(leg)].contact = c.state != LegContactState::kSwing;
    }
    const double c_us = us_since(tc);
    const auto te = Clock::now();
    filter.propagate(s, t_s, legs);
    filter.correct(legs);
    const double e_us = us_since(te);
    const BaseEstimate est = filter.estimate();
    RobotState cs = state;
    cs.base_pos_w = est.pos_w;
    cs.base_quat_wb = est.quat_wb;
    cs.base_linvel_w = est.linvel_w;
    cs.base_angvel_b = est.angvel_b;
    model.state_to_qv(cs, q, v);
    const auto tw = Clock::now();
    failures += wbc.update(q, v, sc.contacts, sc.ref, out) ? 0 : 1;
    const double w_us = us_since(tw);
    const double all_us = us_since(t0);
    if (k < warmup || !filter.initialised()) continue;
    est_us.push_back(e_us);
    contact_us.push_back(c_us);
    tick_us.push_back(all_us);
    wbc_us.push_back(w_us);
  }
  emit("estimator.update_us_median", percentile(est_us, 0.5), "us");
  emit("estimator.update_us_p99", percentile(est_us, 0.99), "us");
  emit("contact.update_us_median", percentile(contact_us, 0.5), "us");
  emit("control.tick_us_median", percentile(tick_us, 0.5), "us");
  emit("control.tick_us_p99", percentile(tick_us, 0.99), "us");
  emit("control.wbc_us_median", percentile(wbc_us, 0.5), "us");
  if (failures) std::fprintf(stderr, "bench_estimation: %d WBC solves failed\n", failures);
  return failures == 0 && filter.counters().gated == 0 ? 0 : 1;
}
