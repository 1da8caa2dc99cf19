// The bench's node on the robot bus: it stands in for ANYmal's 12 joint drives (JointState
// out: the encoder model of proprioception.hpp; JointTorqueCmd in) and its torso IMU
// (TorsoImu), optionally sends the base state for diagnosis (BaseStatePose/Twist = MuJoCo
// truth plus seeded white noise; scenario robot_bus.base_state: truth), and runs the lockstep
// frames (LockstepSync out, LockstepDone in).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec.hpp"
#include "gaussian.hpp"
#include "proprioception.hpp"
#include "scenario.hpp"
#include "sf/bus/sim_bus.hpp"
#include "sf/world/world.hpp"

namespace sf::bench {

constexpr uint32_t kLockstepSyncId = sf::proto::LockstepSync::kId, kLockstepDoneId = sf::proto::LockstepDone::kId,
                   kLockstepEndId = sf::proto::LockstepEnd::kId;

struct TorqueCommand {
  uint64_t apply_at_ns = 0;  // delivery time on the robot bus
  int leg = 0;
  bool damping = false;  // Mode 1: the drive damps (tau = -kd qd) instead
  std::array<double, 3> torque_nm{};
};

class RobotNode {
 public:
  RobotNode(sf::bus::SimBus &bus, const BaseNoise &noise, BaseStateFrames base_state, uint64_t seed);

  // JointState x4 (as the encoders read `joints`), TorsoImu and, when configured,
  // BaseStatePose and BaseStateTwist for this tick, all ready at t_ns.
  void publish_state(uint32_t tick, uint64_t t_ns, const sf::world::JointTruth &joints, const TorsoImuSample &imu,
                     const sf::world::BaseTruth &base);
  void publish_sync(uint32_t tick, uint64_t t_ns);
  // The run is over (Reason 0 complete, 1 aborted): the host ends cleanly when it sees this.
  void publish_end(uint32_t last_tick, bool complete, uint64_t t_ns);
  // Reads what the bus delivered to the bench: torque commands (queued by delivery time)
  // and LockstepDone ticks. Bad frames (CRC, counter, range) are counted, never applied.
  void receive();
  bool done_received(uint32_t tick) const { return last_done_ >= 0 && last_done_ >= tick; }
  // Commands due at t_ns, applied to the held torques (per leg, latest wins).
  void apply_due(uint64_t t_ns, const sf::world::JointTruth &joints, double kd, sf::world::JointArray &torque_nm);

  int port() const { return port_; }
  uint64_t bad_frames() const { return bad_frames_; }
  uint64_t commands() const { return commands_; }
  uint64_t stale_commands() const { return stale_commands_; }

 private:
  void publish_base_state(uint32_t tick, uint64_t t_ns, const sf::world::BaseTruth &b);

  sf::bus::SimBus &bus_;
  int port_;
  Codec codec_;
  BaseNoise noise_;
  BaseStateFrames base_state_;
  SeededGaussian gaussian_;
  std::vector<TorqueCommand> queue_;
  std::array<bool, sf::world::kLegs> damping_{};  // per leg: its last JointTorqueCmd asked for damping
  int64_t last_done_ = -1;
  uint32_t tick_ = 0;
  uint64_t bad_frames_ = 0, commands_ = 0, stale_commands_ = 0;
};

}  // namespace sf::bench
