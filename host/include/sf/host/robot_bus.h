// Robot bus (protocol/README.md): JointState x4 and TorsoImu in (the robot's own sensors),
// BaseStatePose/Twist in when the bench sends them for diagnosis, JointTorqueCmd x4 out, and
// the lockstep handshake (LockstepSync in, LockstepDone out) that makes a bench run
// independent of machine speed.
#pragma once

#include <array>
#include <cstdint>

#include "sf/host/can_link.h"
#include "sf/host/message_codec.h"
#include "sf/host/robot_model.h"
#include "sf/protocol.hpp"

namespace sf::host {

struct LockstepTick {
  uint32_t tick = 0;
  uint64_t sim_time_us = 0;
};

// The torso IMU's last sample (TorsoImu), in the axes of the URDF imu_link.
struct TorsoImuReading {
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();
  bool saturated_gyro = false, saturated_accel = false, device_error = false;
};

// kEnded: the bench sent LockstepEnd (the run is over); kClosed: the bus closed without it.
enum class BusWait { kSync, kTimeout, kEnded, kClosed };

class RobotBus {
 public:
  explicit RobotBus(CanLink &link);

  // Receives state frames until LockstepSync arrives (kSync, `out` filled), the timeout
  // passes or the link closes.
  BusWait wait_for_sync(int timeout_ms, LockstepTick &out);
  // Receives whatever is waiting (hardware: no lockstep); returns the frames handled.
  int drain();

  // Joints (and, when the bench sends it, the diagnostic base state).
  const RobotState &state() const { return state_; }
  const TorsoImuReading &torso_imu() const { return imu_; }
  // True when every state frame (4 joints, torso IMU, and pose + twist once any was seen)
  // of `tick` has arrived.
  bool state_complete(uint32_t tick) const;
  // Ticks since the oldest JointState (joints) or base-state frame (base) was new at `tick`
  // (0: all of this tick; UINT32_MAX: one never arrived); `oldest` names that frame.
  uint32_t joint_state_age_ticks(uint32_t tick, const char **oldest = nullptr) const;
  uint32_t base_state_age_ticks(uint32_t tick, const char **oldest = nullptr) const;
  uint32_t torso_imu_age_ticks(uint32_t tick) const;
  // The diagnostic BaseStatePose/Twist frames have been seen at least once.
  bool base_state_seen() const { return (seen_mask_ & kBaseMask) != 0; }
  // New TorsoImu samples since the last call (0: none arrived; more than 1: some were
  // received late and only the newest is kept).
  uint32_t take_imu_count() {
    const uint32_t n = imu_new_;
    imu_new_ = 0;
    return n;
  }
  bool any_state_received() const { return seen_mask_ != 0; }
  // After kEnded: the run's last tick and whether the bench called it complete.
  uint32_t end_tick() const { return end_tick_; }
  bool end_complete() const { return end_complete_; }

  bool send_torques(uint32_t tick, const std::array<double, kNumJoints> &torque_nm, bool damping);
  bool send_done(uint32_t tick);

  const FrameDecoder &decoder() const { return decoder_; }

 private:
  void handle(const CanFrame &f, LockstepTick *sync, bool *got_sync);
  uint32_t age_ticks(uint32_t tick, size_t first, size_t last, const char **oldest) const;
  static const char *state_frame_name(size_t slot);  // its DBC name: a log label

  CanLink &link_;
  FrameDecoder decoder_;
  FrameEncoder encoder_;
  RobotState state_;
  // One slot per state frame: the legs' JointStates (slot = leg), BaseStatePose, BaseStateTwist,
  // TorsoImu; bit k of seen_mask_ says slot k was received.
  static constexpr uint32_t kPoseBit = kNumLegs, kTwistBit = kNumLegs + 1, kImuBit = kNumLegs + 2;
  static constexpr uint32_t kJointMask = (1u << kNumLegs) - 1u, kBaseMask = (1u << kPoseBit) | (1u << kTwistBit);
  std::array<uint32_t, kImuBit + 1> tick_of_{};  // last tick per state frame
  uint32_t seen_mask_ = 0;
  TorsoImuReading imu_;
  uint32_t imu_new_ = 0;
  bool ended_ = false, end_complete_ = false;
  uint32_t end_tick_ = 0;
};

}  // namespace sf::host
