#include "sf/host/robot_bus.h"

#include <algorithm>
#include <cmath>

namespace sf::host {
namespace {

namespace proto = sf::proto;

bool joint_state_id(uint32_t id) {
  return proto::id_type(id) == proto::JointState::kType && proto::is_foot_node(proto::id_node(id));
}

}  // namespace

RobotBus::RobotBus(CanLink &link) : link_(link) {}

void RobotBus::handle(const CanFrame &f, LockstepTick *sync, bool *got_sync) {
  const bool known = f.id == proto::LockstepSync::kId || f.id == proto::LockstepEnd::kId ||
                     f.id == proto::BaseStatePose::kId || f.id == proto::BaseStateTwist::kId ||
                     f.id == proto::TorsoImu::kId || joint_state_id(f.id);
  if (!known) return;  // e.g. another host's commands echoed on the bus
  double v[SF_MSG_MAX_SIGNALS];
  if (decoder_.decode(f, v) != SF_FRAME_OK) return;
  if (f.id == proto::LockstepEnd::kId) {
    const auto m = proto::LockstepEnd::from_values(v);
    ended_ = true;
    end_tick_ = m.tick;
    end_complete_ = m.reason == proto::EndReason::kComplete;
  } else if (f.id == proto::LockstepSync::kId) {
    const auto m = proto::LockstepSync::from_values(v);
    sync->tick = m.tick;
    sync->sim_time_us = m.sim_time_us;
    *got_sync = true;
  } else if (f.id == proto::BaseStatePose::kId) {
    const auto m = proto::BaseStatePose::from_values(v);
    state_.base_pos_w = Eigen::Vector3d(m.position_x, m.position_y, m.position_z);
    state_.base_quat_wb = Eigen::Quaterniond(m.quat_w, m.quat_x, m.quat_y, m.quat_z).normalized();
    tick_of_[kPoseBit] = m.tick;
    seen_mask_ |= 1u << kPoseBit;
  } else if (f.id == proto::TorsoImu::kId) {
    const auto m = proto::TorsoImu::from_values(v);
    imu_.gyro_radps = Eigen::Vector3d(m.ang_rate_x, m.ang_rate_y, m.ang_rate_z);
    imu_.accel_mps2 = Eigen::Vector3d(m.spec_force_x, m.spec_force_y, m.spec_force_z);
    imu_.saturated_gyro = m.saturated_gyro;
    imu_.saturated_accel = m.saturated_accel;
    imu_.device_error = m.device_error;
    tick_of_[kImuBit] = m.tick;
    seen_mask_ |= 1u << kImuBit;
    ++imu_new_;
  } else if (f.id == proto::BaseStateTwist::kId) {
    const auto m = proto::BaseStateTwist::from_values(v);
    state_.base_linvel_w = Eigen::Vector3d(m.lin_vel_x, m.lin_vel_y, m.lin_vel_z);
    state_.base_angvel_b = Eigen::Vector3d(m.ang_vel_x, m.ang_vel_y, m.ang_vel_z);
    tick_of_[kTwistBit] = m.tick;
    seen_mask_ |= 1u << kTwistBit;
  } else {
    const auto m = proto::JointState::from_values(v);
    const size_t leg = static_cast<size_t>(proto::foot_leg(proto::id_node(f.id)));
    const double pos[kJointsPerLeg] = {m.position_haa, m.position_hfe, m.position_kfe};
    const double vel[kJointsPerLeg] = {m.velocity_haa, m.velocity_hfe, m.velocity_kfe};
    const double tau[kJointsPerLeg] = {m.torque_haa, m.torque_hfe, m.torque_kfe};
    for (size_t j = 0; j < static_cast<size_t>(kJointsPerLeg); ++j) {
      state_.joint_pos_rad[leg * kJointsPerLeg + j] = pos[j];
      state_.joint_vel_radps[leg * kJointsPerLeg + j] = vel[j];
      state_.joint_torque_nm[leg * kJointsPerLeg + j] = tau[j];
    }
    tick_of_[leg] = m.tick;
    seen_mask_ |= 1u << leg;
  }
}

BusWait RobotBus::wait_for_sync(int timeout_ms, LockstepTick &out) {
  CanFrame f;
  bool got = false;
  while (!got) {
    const RecvStatus st = link_.receive(f, timeout_ms);
    if (st == RecvStatus::kTimeout) return BusWait::kTimeout;
    if (st == RecvStatus::kClosed) return BusWait::kClosed;
    if (st == RecvStatus::kFrame) handle(f, &out, &got);
    if (ended_) return BusWait::kEnded;
  }
  return BusWait::kSync;
}

int RobotBus::drain() {
  CanFrame f;
  LockstepTick ignored;
  bool got = false;
  int n = 0;
  for (;;) {
    const RecvStatus st = link_.receive(f, 0);
    if (st == RecvStatus::kFrame) {
      handle(f, &ignored, &got);
      ++n;
    } else if (st != RecvStatus::kErrorFrame) {
      return n;
    }
  }
}

bool RobotBus::state_complete(uint32_t tick) const {
  const uint32_t need = kJointMask | (1u << kImuBit) | (base_state_seen() ? kBaseMask : 0u);
  if ((seen_mask_ & need) != need) return false;
  for (size_t k = 0; k < tick_of_.size(); ++k)
    if ((need & (1u << k)) && tick_of_[k] != tick) return false;
  return true;
}

const char *RobotBus::state_frame_name(size_t slot) {
  if (slot < static_cast<size_t>(kNumLegs)) return proto::JointState::kFootNames[slot];
  if (slot == kPoseBit) return proto::BaseStatePose::kName;
  return slot == kTwistBit ? proto::BaseStateTwist::kName : proto::TorsoImu::kName;
}

uint32_t RobotBus::age_ticks(uint32_t tick, size_t first, size_t last, const char **oldest) const {
  uint32_t age = 0;
  size_t worst = first;
  for (size_t k = first; k < last; ++k) {
    const uint32_t a = !(seen_mask_ & (1u << k)) ? UINT32_MAX : (tick >= tick_of_[k] ? tick - tick_of_[k] : 0u);
    if (a > age) {
      age = a;
      worst = k;
    }
  }
  if (oldest) *oldest = state_frame_name(worst);
  return age;
}

uint32_t RobotBus::joint_state_age_ticks(uint32_t tick, const char **oldest) const {
  return age_ticks(tick, 0, kNumLegs, oldest);
}
uint32_t RobotBus::base_state_age_ticks(uint32_t tick, const char **oldest) const {
  return age_ticks(tick, kNumLegs, kImuBit, oldest);
}
uint32_t RobotBus::torso_imu_age_ticks(uint32_t tick) const { return age_ticks(tick, kImuBit, kImuBit + 1, nullptr); }

bool RobotBus::send_torques(uint32_t tick, const std::array<double, kNumJoints> &torque_nm, bool damping) {
  using Cmd = proto::JointTorqueCmd;
  bool ok = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    // The frame carries +-80 Nm; the controller's limit keeps it inside, this guards NaN.
    const auto tau = [&](int j) {
      const double t = torque_nm[static_cast<size_t>(leg * kJointsPerLeg + j)];
      return damping || !std::isfinite(t) ? 0.0 : std::clamp(t, Cmd::kTorqueHaaMin, Cmd::kTorqueHaaMax);
    };
    Cmd m;
    m.tick = tick;
    m.torque_haa = tau(0);
    m.torque_hfe = tau(1);
    m.torque_kfe = tau(2);
    m.mode = damping ? proto::JointMode::kDamping : proto::JointMode::kTorque;
    double v[SF_MSG_MAX_SIGNALS] = {};
    m.to_values(v);
    CanFrame f;
    ok = encoder_.encode(Cmd::id(proto::foot_node(leg)), v, f) && link_.send(f) && ok;
  }
  return ok;
}

bool RobotBus::send_done(uint32_t tick) {
  proto::LockstepDone m;
  m.tick = tick;
  double v[SF_MSG_MAX_SIGNALS] = {};
  m.to_values(v);
  CanFrame f;
  return encoder_.encode(proto::LockstepDone::kId, v, f) && link_.send(f);
}

}  // namespace sf::host
