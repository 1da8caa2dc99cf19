#include "robot_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf::bench {

namespace proto = sf::proto;

RobotNode::RobotNode(sf::bus::SimBus &bus, const BaseNoise &noise, BaseStateFrames base_state, uint64_t seed)
    : bus_(bus), port_(bus.attach("bench")), noise_(noise), base_state_(base_state), gaussian_(seed) {}

void RobotNode::publish_state(uint32_t tick, uint64_t t_ns, const sf::world::JointTruth &j, const TorsoImuSample &imu,
                              const sf::world::BaseTruth &b) {
  using proto::JointState;
  tick_ = tick;
  const auto vel = [](double v) { return std::clamp(v, JointState::kVelocityHaaMin, JointState::kVelocityHaaMax); };
  for (int l = 0; l < sf::world::kLegs; ++l) {
    const size_t k = 3 * static_cast<size_t>(l);  // HAA, HFE, KFE of leg l
    JointState m;
    m.tick = tick;
    m.position_haa = j.position_rad[k];
    m.position_hfe = j.position_rad[k + 1];
    m.position_kfe = j.position_rad[k + 2];
    m.velocity_haa = vel(j.velocity_radps[k]);
    m.velocity_hfe = vel(j.velocity_radps[k + 1]);
    m.velocity_kfe = vel(j.velocity_radps[k + 2]);
    m.torque_haa = j.torque_nm[k];
    m.torque_hfe = j.torque_nm[k + 1];
    m.torque_kfe = j.torque_nm[k + 2];
    bus_.submit(port_, codec_.encode(JointState::id(proto::foot_node(l)), m, t_ns));
  }
  using Imu = proto::TorsoImu;
  const auto rate = [&](int i) {
    return std::clamp(imu.angular_rate_radps[static_cast<size_t>(i)], Imu::kAngRateXMin, Imu::kAngRateXMax);
  };
  const auto force = [&](int i) {
    return std::clamp(imu.specific_force_mps2[static_cast<size_t>(i)], Imu::kSpecForceXMin, Imu::kSpecForceXMax);
  };
  Imu m;
  m.tick = tick;
  m.ang_rate_x = rate(0);
  m.ang_rate_y = rate(1);
  m.ang_rate_z = rate(2);
  m.spec_force_x = force(0);
  m.spec_force_y = force(1);
  m.spec_force_z = force(2);
  m.saturated_gyro = imu.saturated_gyro;
  m.saturated_accel = imu.saturated_accel;
  m.device_error = false;  // the model has no internal failure (a fault can drop or corrupt the frame)
  bus_.submit(port_, codec_.encode(Imu::kId, m, t_ns));
  if (base_state_ == BaseStateFrames::truth) publish_base_state(tick, t_ns, b);
}

void RobotNode::publish_base_state(uint32_t tick, uint64_t t_ns, const sf::world::BaseTruth &b) {
  // The bench's stand-in for a base estimator: truth + noise (orientation noise as a small
  // rotation vector). Diagnosis only: a real robot's bus has no such frames.: truth + noise (orientation noise as a
  // small rotation vector).
  std::array<double, 4> q = b.quat;
  if (noise_.orientation_rad > 0.0) {
    const double rx = gaussian_() * noise_.orientation_rad, ry = gaussian_() * noise_.orientation_rad,
                 rz = gaussian_() * noise_.orientation_rad;
    const std::array<double, 4> d{1.0, rx / 2, ry / 2, rz / 2};
    q = {q[0] * d[0] - q[1] * d[1] - q[2] * d[2] - q[3] * d[3], q[0] * d[1] + q[1] * d[0] + q[2] * d[3] - q[3] * d[2],
         q[0] * d[2] - q[1] * d[3] + q[2] * d[0] + q[3] * d[1], q[0] * d[3] + q[1] * d[2] - q[2] * d[1] + q[3] * d[0]};
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double &c : q) c /= n;
  }
  auto noisy = [this](double v, double sd) { return sd > 0.0 ? v + gaussian_() * sd : v; };
  proto::BaseStatePose pose;
  pose.tick = tick;
  pose.position_x = noisy(b.pos_m[0], noise_.position_m);
  pose.position_y = noisy(b.pos_m[1], noise_.position_m);
  pose.position_z = noisy(b.pos_m[2], noise_.position_m);
  pose.quat_w = q[0];
  pose.quat_x = q[1];
  pose.quat_y = q[2];
  pose.quat_z = q[3];
  bus_.submit(port_, codec_.encode(proto::BaseStatePose::kId, pose, t_ns));
  using Twist = proto::BaseStateTwist;
  const auto lin = [&](int i) {
    return std::clamp(noisy(b.linvel_world_mps[i], noise_.linear_velocity_mps), Twist::kLinVelXMin, Twist::kLinVelXMax);
  };
  const auto ang = [&](int i) {
    return std::clamp(noisy(b.angvel_body_radps[i], noise_.angular_velocity_radps), Twist::kAngVelXMin,
                      Twist::kAngVelXMax);
  };
  Twist tw;  // the noise draws in the order X lin, X ang, Y lin, ... as before
  tw.tick = tick;
  tw.lin_vel_x = lin(0);
  tw.ang_vel_x = ang(0);
  tw.lin_vel_y = lin(1);
  tw.ang_vel_y = ang(1);
  tw.lin_vel_z = lin(2);
  tw.ang_vel_z = ang(2);
  bus_.submit(port_, codec_.encode(Twist::kId, tw, t_ns));
}

void RobotNode::publish_sync(uint32_t tick, uint64_t t_ns) {
  proto::LockstepSync m;
  m.tick = tick;
  m.sim_time_us = t_ns / 1000;
  bus_.submit(port_, codec_.encode(proto::LockstepSync::kId, m, t_ns));
}

void RobotNode::publish_end(uint32_t last_tick, bool complete, uint64_t t_ns) {
  proto::LockstepEnd m;
  m.tick = last_tick;
  m.reason = complete ? proto::EndReason::kComplete : proto::EndReason::kAborted;
  bus_.submit(port_, codec_.encode(proto::LockstepEnd::kId, m, t_ns));
}

void RobotNode::receive() {
  using Cmd = proto::JointTorqueCmd;
  sf::bus::Frame f;
  Codec::Values v{};
  const char *status = "";
  while (bus_.receive(port_, f)) {
    const bool cmd = proto::id_type(f.id) == Cmd::kType && proto::is_foot_node(proto::id_node(f.id));
    if (f.id != proto::LockstepDone::kId && !cmd) continue;  // not for the drives
    if (!codec_.decode(f, v, status)) {
      if (bad_frames_++ < 5) std::fprintf(stderr, "hil_sim: robot bus frame 0x%03X rejected: %s\n", f.id, status);
      continue;
    }
    if (f.id == proto::LockstepDone::kId) {
      last_done_ = std::max<int64_t>(last_done_, proto::LockstepDone::from_values(v.data()).tick);
      continue;
    }
    const Cmd m = Cmd::from_values(v.data());
    if (m.tick != tick_) {
      ++stale_commands_;  // a command for another tick: a late or replayed frame
      continue;
    }
    TorqueCommand c;
    c.apply_at_ns = f.t_ns;
    c.leg = proto::foot_leg(proto::id_node(f.id));
    c.damping = m.mode == proto::JointMode::kDamping;
    c.torque_nm = {m.torque_haa, m.torque_hfe, m.torque_kfe};
    queue_.push_back(c);
    ++commands_;
  }
}

void RobotNode::apply_due(uint64_t t_ns, const sf::world::JointTruth &joints, double kd,
                          sf::world::JointArray &torque_nm) {
  auto it = queue_.begin();
  while (it != queue_.end()) {
    if (it->apply_at_ns > t_ns) {
      ++it;
      continue;
    }
    damping_[it->leg] = it->damping;
    for (int k = 0; k < 3; ++k) torque_nm[3 * it->leg + k] = it->torque_nm[k];
    it = queue_.erase(it);
  }
  for (int l = 0; l < sf::world::kLegs; ++l)
    if (damping_[l])
      for (int k = 0; k < 3; ++k) torque_nm[3 * l + k] = -kd * joints.velocity_radps[3 * l + k];
}

}  // namespace sf::bench
