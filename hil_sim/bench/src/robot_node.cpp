#include "robot_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf::bench {

RobotNode::RobotNode(sf::bus::SimBus& bus, const BaseNoise& noise, BaseStateFrames base_state, uint64_t seed)
    : bus_(bus), port_(bus.attach("bench")), noise_(noise), base_state_(base_state), gaussian_(seed) {}

void RobotNode::publish_state(uint32_t tick, uint64_t t_ns, const sf::world::JointTruth& j,
                              const TorsoImuSample& imu, const sf::world::BaseTruth& b) {
  tick_ = tick;
  static const char* kJ[3] = {"HAA", "HFE", "KFE"};
  for (int l = 0; l < sf::world::kLegs; ++l) {
    std::map<std::string, double> v{{"Tick", tick}};
    for (int k = 0; k < 3; ++k) {
      v[std::string("Position_") + kJ[k]] = j.position_rad[3 * l + k];
      v[std::string("Velocity_") + kJ[k]] = std::clamp(j.velocity_radps[3 * l + k], -32.0, 32.0);
      v[std::string("Torque_") + kJ[k]] = j.torque_nm[3 * l + k];
    }
    bus_.submit(port_, codec_.encode(kJointStateId + 1 + l, v, t_ns));
  }
  const char* axes = "XYZ";
  std::map<std::string, double> iv{{"Tick", tick}, {"Saturated_Gyro", imu.saturated_gyro ? 1.0 : 0.0},
                                   {"Saturated_Accel", imu.saturated_accel ? 1.0 : 0.0}, {"DeviceError", 0.0}};
  for (int i = 0; i < 3; ++i) {
    iv[std::string("AngRate_") + axes[i]] = std::clamp(imu.angular_rate_radps[i], -20.0, 20.0);
    iv[std::string("SpecForce_") + axes[i]] = std::clamp(imu.specific_force_mps2[i], -400.0, 400.0);
  }
  bus_.submit(port_, codec_.encode(kTorsoImuId, iv, t_ns));
  if (base_state_ == BaseStateFrames::truth) publish_base_state(tick, t_ns, b);
}

void RobotNode::publish_base_state(uint32_t tick, uint64_t t_ns, const sf::world::BaseTruth& b) {
  // The bench's stand-in for a base estimator: truth + noise (orientation noise as a small
  // rotation vector). Diagnosis only: a real robot's bus has no such frames.: truth + noise (orientation noise as a small rotation vector).
  std::array<double, 4> q = b.quat;
  if (noise_.orientation_rad > 0.0) {
    const double rx = gaussian_() * noise_.orientation_rad, ry = gaussian_() * noise_.orientation_rad,
                 rz = gaussian_() * noise_.orientation_rad;
    const std::array<double, 4> d{1.0, rx / 2, ry / 2, rz / 2};
    q = {q[0] * d[0] - q[1] * d[1] - q[2] * d[2] - q[3] * d[3],
         q[0] * d[1] + q[1] * d[0] + q[2] * d[3] - q[3] * d[2],
         q[0] * d[2] - q[1] * d[3] + q[2] * d[0] + q[3] * d[1],
         q[0] * d[3] + q[1] * d[2] - q[2] * d[1] + q[3] * d[0]};
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& c : q) c /= n;
  }
  auto noisy = [this](double v, double sd) { return sd > 0.0 ? v + gaussian_() * sd : v; };
  bus_.submit(port_, codec_.encode(kBasePoseId, {
      {"Tick", tick}, {"Position_X", noisy(b.pos_m[0], noise_.position_m)},
      {"Position_Y", noisy(b.pos_m[1], noise_.position_m)},
      {"Position_Z", noisy(b.pos_m[2], noise_.position_m)},
      {"Quat_W", q[0]}, {"Quat_X", q[1]}, {"Quat_Y", q[2]}, {"Quat_Z", q[3]}}, t_ns));
  const char* axes = "XYZ";
  std::map<std::string, double> tw{{"Tick", tick}};
  for (int i = 0; i < 3; ++i) {
    tw[std::string("LinVel_") + axes[i]] =
        std::clamp(noisy(b.linvel_world_mps[i], noise_.linear_velocity_mps), -32.0, 32.0);
    tw[std::string("AngVel_") + axes[i]] =
        std::clamp(noisy(b.angvel_body_radps[i], noise_.angular_velocity_radps), -32.0, 32.0);
  }
  bus_.submit(port_, codec_.encode(kBaseTwistId, tw, t_ns));
}

void RobotNode::publish_sync(uint32_t tick, uint64_t t_ns) {
  bus_.submit(port_, codec_.encode(kLockstepSyncId,
                                   {{"Tick", tick}, {"SimTime_us", static_cast<double>(t_ns / 1000)}},
                                   t_ns));
}

void RobotNode::publish_end(uint32_t last_tick, bool complete, uint64_t t_ns) {
  bus_.submit(port_, codec_.encode(kLockstepEndId, {{"Tick", last_tick}, {"Reason", complete ? 0.0 : 1.0}}, t_ns));
}

void RobotNode::receive() {
  sf::bus::Frame f;
  std::map<std::string, double> v;
  std::string status;
  while (bus_.receive(port_, f)) {
    const bool cmd = f.id > kJointTorqueCmdId && f.id <= kJointTorqueCmdId + 4;
    if (f.id != kLockstepDoneId && !cmd) continue;  // not for the drives
    if (!codec_.decode(f, v, status)) {
      if (bad_frames_++ < 5)
        std::fprintf(stderr, "hil_sim: robot bus frame 0x%03X rejected: %s\n", f.id, status.c_str());
      continue;
    }
    if (f.id == kLockstepDoneId) {
      last_done_ = std::max<int64_t>(last_done_, static_cast<int64_t>(v["Tick"]));
      continue;
    }
    if (static_cast<uint32_t>(v["Tick"]) != tick_) {
      ++stale_commands_;  // a command for another tick: a late or replayed frame
      continue;
    }
    TorqueCommand c;
    c.apply_at_ns = f.t_ns;
    c.leg = static_cast<int>(f.id - kJointTorqueCmdId - 1);
    c.damping = v["Mode"] == 1.0;
    c.torque_nm = {v["Torque_HAA"], v["Torque_HFE"], v["Torque_KFE"]};
    queue_.push_back(c);
    ++commands_;
  }
}

void RobotNode::apply_due(uint64_t t_ns, const sf::world::JointTruth& joints, double kd,
                          sf::world::JointArray& torque_nm) {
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
      for (int k = 0; k < 3; ++k)
        torque_nm[3 * l + k] = -kd * joints.velocity_radps[3 * l + k];
}

}  // namespace sf::bench
