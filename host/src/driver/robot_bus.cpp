#include "sf/host/robot_bus.h"

#include <algorithm>
#include <cmath>

namespace sf::host {
namespace {

constexpr uint32_t kIdSync = 0x200, kIdDone = 0x201, kIdEnd = 0x202, kIdTorqueBase = 0x210, kIdJointBase = 0x220,
                   kIdPose = 0x230, kIdTwist = 0x231, kIdImu = 0x232;

enum JointSig { kJTick, kPosHaa, kPosHfe, kPosKfe, kVelHaa, kVelHfe, kVelKfe, kTorHaa };
enum ImuSig { kITick, kGx, kGy, kGz, kAx, kAy, kAz, kSatG, kSatA, kDevErr };
enum TorqueSig { kTTick, kTauHaa, kTauHfe, kTauKfe, kTMode };
enum PoseSig { kPTick, kPx, kPy, kPz, kQw, kQx, kQy, kQz };
enum TwistSig { kWTick, kVx, kVy, kVz, kWx, kWy, kWz };

// A decoded u64 signal (0 .. 2^64 after the range check): the raw all-ones value decodes to
// exactly 2^64 as a double, which a plain cast cannot hold (undefined behaviour; found by
// fuzzing the robot bus).
uint64_t to_u64(double v) {
  if (!(v > 0.0)) return 0;
  return v >= 18446744073709551616.0 ? UINT64_MAX : static_cast<uint64_t>(v);
}

}  // namespace

RobotBus::RobotBus(CanLink& link)
    : link_(link),
      sync_(kIdSync, {"Tick", "SimTime_us"}),
      done_(kIdDone, {"Tick"}),
      end_(kIdEnd, {"Tick", "Reason"}),
      joint_state_(kIdJointBase + 1, {"Tick", "Position_HAA", "Position_HFE", "Position_KFE",
                                      "Velocity_HAA", "Velocity_HFE", "Velocity_KFE", "Torque_HAA",
                                      "Torque_HFE", "Torque_KFE"}),
      torque_cmd_(kIdTorqueBase + 1, {"Tick", "Torque_HAA", "Torque_HFE", "Torque_KFE", "Mode"}),
      pose_(kIdPose, {"Tick", "Position_X", "Position_Y", "Position_Z", "Quat_W", "Quat_X", "Quat_Y", "Quat_Z"}),
      twist_(kIdTwist, {"Tick", "LinVel_X", "LinVel_Y", "LinVel_Z", "AngVel_X", "AngVel_Y", "AngVel_Z"}),
      imu_codec_(kIdImu, {"Tick", "AngRate_X", "AngRate_Y", "AngRate_Z", "SpecForce_X", "SpecForce_Y",
                          "SpecForce_Z", "Saturated_Gyro", "Saturated_Accel", "DeviceError"}) {}

void RobotBus::handle(const CanFrame& f, LockstepTick* sync, bool* got_sync) {
  const bool known = f.id == kIdSync || f.id == kIdEnd || f.id == kIdPose || f.id == kIdTwist || f.id == kIdImu ||
                     (f.id > kIdJointBase && f.id <= kIdJointBase + kNumLegs);
  if (!known) return;  // e.g. another host's commands echoed on the bus
  double v[SF_MSG_MAX_SIGNALS];
  if (decoder_.decode(f, v) != SF_FRAME_OK) return;
  if (f.id == kIdEnd) {
    ended_ = true;
    end_tick_ = static_cast<uint32_t>(end_.get(v, 0));
    end_complete_ = end_.get(v, 1) == 0.0;
  } else if (f.id == kIdSync) {
    sync->tick = static_cast<uint32_t>(sync_.get(v, 0));
    sync->sim_time_us = to_u64(sync_.get(v, 1));
    *got_sync = true;
  } else if (f.id == kIdPose) {
    state_.base_pos_w = Eigen::Vector3d(pose_.get(v, kPx), pose_.get(v, kPy), pose_.get(v, kPz));
    state_.base_quat_wb = Eigen::Quaterniond(pose_.get(v, kQw), pose_.get(v, kQx), pose_.get(v, kQy),
                                             pose_.get(v, kQz)).normalized();
    tick_of_[4] = static_cast<uint32_t>(pose_.get(v, kPTick));
    seen_mask_ |= 1u << 4;
  } else if (f.id == kIdImu) {
    const auto& c = imu_codec_;
    imu_.gyro_radps = Eigen::Vector3d(c.get(v, kGx), c.get(v, kGy), c.get(v, kGz));
    imu_.accel_mps2 = Eigen::Vector3d(c.get(v, kAx), c.get(v, kAy), c.get(v, kAz));
    imu_.saturated_gyro = c.get(v, kSatG) != 0.0;
    imu_.saturated_accel = c.get(v, kSatA) != 0.0;
    imu_.device_error = c.get(v, kDevErr) != 0.0;
    tick_of_[kImuBit] = static_cast<uint32_t>(c.get(v, kITick));
    seen_mask_ |= 1u << kImuBit;
    ++imu_new_;
  } else if (f.id == kIdTwist) {
    state_.base_linvel_w = Eigen::Vector3d(twist_.get(v, kVx), twist_.get(v, kVy), twist_.get(v, kVz));
    state_.base_angvel_b = Eigen::Vector3d(twist_.get(v, kWx), twist_.get(v, kWy), twist_.get(v, kWz));
    tick_of_[5] = static_cast<uint32_t>(twist_.get(v, kWTick));
    seen_mask_ |= 1u << 5;
  } else {
    const size_t leg = f.id - kIdJointBase - 1;  // the four layouts are identical
    for (int j = 0; j < kJointsPerLeg; ++j) {
      state_.joint_pos_rad[leg * kJointsPerLeg + static_cast<size_t>(j)] = joint_state_.get(v, kPosHaa + j);
      state_.joint_vel_radps[leg * kJointsPerLeg + static_cast<size_t>(j)] = joint_state_.get(v, kVelHaa + j);
      state_.joint_torque_nm[leg * kJointsPerLeg + static_cast<size_t>(j)] = joint_state_.get(v, kTorHaa + j);
    }
    tick_of_[leg] = static_cast<uint32_t>(joint_state_.get(v, kJTick));
    seen_mask_ |= 1u << leg;
  }
}

BusWait RobotBus::wait_for_sync(int timeout_ms, LockstepTick& out) {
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
  const uint32_t need = 0x0Fu | (1u << kImuBit) | (base_state_seen() ? kBaseMask : 0u);
  if ((seen_mask_ & need) != need) return false;
  for (size_t k = 0; k < tick_of_.size(); ++k)
    if ((need & (1u << k)) && tick_of_[k] != tick) return false;
  return true;
}

namespace {
constexpr std::array<const char*, 7> kStateFrameNames{"JointState_LF", "JointState_RF", "JointState_LH",
                                                      "JointState_RH", "BaseStatePose", "BaseStateTwist",
                                                      "TorsoImu"};
}  // namespace

uint32_t RobotBus::age_ticks(uint32_t tick, size_t first, size_t last, const char** oldest) const {
  uint32_t age = 0;
  size_t worst = first;
  for (size_t k = first; k < last; ++k) {
    const uint32_t a = !(seen_mask_ & (1u << k)) ? UINT32_MAX : (tick >= tick_of_[k] ? tick - tick_of_[k] : 0u);
    if (a > age) {
      age = a;
      worst = k;
    }
  }
  if (oldest) *oldest = kStateFrameNames[worst];
  return age;
}

uint32_t RobotBus::joint_state_age_ticks(uint32_t tick, const char** oldest) const {
  return age_ticks(tick, 0, kNumLegs, oldest);
}
uint32_t RobotBus::base_state_age_ticks(uint32_t tick, const char** oldest) const {
  return age_ticks(tick, kNumLegs, kImuBit, oldest);
}
uint32_t RobotBus::torso_imu_age_ticks(uint32_t tick) const { return age_ticks(tick, kImuBit, kImuBit + 1, nullptr); }

bool RobotBus::send_torques(uint32_t tick, const std::array<double, kNumJoints>& torque_nm, bool damping) {
  bool ok = true;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    double v[SF_MSG_MAX_SIGNALS] = {};
    torque_cmd_.set(v, kTTick, tick);
    for (int j = 0; j < kJointsPerLeg; ++j) {
      // The frame carries +-80 Nm; the controller's limit keeps it inside, this guards NaN.
      const double t = torque_nm[static_cast<size_t>(leg * kJointsPerLeg + j)];
      torque_cmd_.set(v, kTauHaa + j, damping || !std::isfinite(t) ? 0.0 : std::clamp(t, -80.0, 80.0));
    }
    torque_cmd_.set(v, kTMode, damping ? 1.0 : 0.0);
    CanFrame f;
    ok = encoder_.encode(kIdTorqueBase + static_cast<uint32_t>(leg) + 1, v, f) && link_.send(f) && ok;
  }
  return ok;
}

bool RobotBus::send_done(uint32_t tick) {
  double v[SF_MSG_MAX_SIGNALS] = {};
  done_.set(v, 0, tick);
  CanFrame f;
  return encoder_.encode(kIdDone, v, f) && link_.send(f);
}

}  // namespace sf::host
