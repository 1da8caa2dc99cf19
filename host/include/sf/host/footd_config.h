// footd's configuration file (YAML), validated as a whole: every key known, every value of
// the right type and range. A bad file is refused with one message naming the file, the key
// and what is wrong (FootdConfigError).
#pragma once

#include <stdexcept>
#include <string>

#include "sf/host/command_guard.h"
#include "sf/host/foot_driver.h"
#include "sf/host/standing.h"
#include "sf/host/velocity_command.h"
#include "sf/host/walking.h"
#include "sf/host/state_estimation.h"
#include "sf/host/wbc.h"

namespace sf::host {

class FootdConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LinkConfig {
  enum class Type { kBench, kSocketCan } type = Type::kBench;
  std::string socket_path;  // bench
  std::string interface;    // socketcan
};

enum class LoopClock { kLockstep, kWall };

struct FootdConfig {
  std::string source;  // the file it was read from
  std::string robot_params_path;
  std::string share_dir;
  LinkConfig foot_bus, robot_bus;
  LoopClock clock = LoopClock::kLockstep;
  double rate_hz = 400.0;
  double sync_timeout_s = 10.0;  // lockstep: no LockstepSync for this long = bench hung (0: never)
  double run_for_s = 0.0;        // 0 = until SIGINT/SIGTERM or the bench closes the bus
  WbcSettings wbc;
  // Time constant of the stance normals the terrain-aware WBC uses (controller.normal_tau_s;
  // stance_normal.h says why; 0: the sole's sensed normal of each tick).
  double stance_normal_tau_s = 0.1;
  double stance_normal_settle_s = 0.1;  // ... after this long in stance (controller.normal_settle_s)
  StandingSettings standing;
  // Locomotion (the `locomotion` section; absent: footd only stands, as before).
  bool locomotion = false;
  WalkingSettings walking;
  VelocityLimits velocity_limits;
  VelocityProfile profile;   // scripted commands (host time)
  int command_udp_port = 0;  // live command endpoint on 127.0.0.1 (0: none); see command_endpoint.h
  FootDriverSettings feet;
  int feet_state_rate_hz = 400;
  GuardSettings guard;
  // Lockstep: a tick may use robot-state frames up to this many ticks old (a lost frame is
  // bridged by the previous one); older, and the tick has no state, so the command guard
  // holds and then damps (the safe mode). The base state (the torso IMU and estimator's
  // output) may be older than the joints: a standing base moves < 1 mm in 60 ms, a joint
  // drives the leg it belongs to.
  uint32_t joint_state_max_age_ticks = 8;  // 20 ms at 400 Hz
  uint32_t base_state_max_age_ticks = 24;  // 60 ms (base_source bus only)
  // The base state (estimation.*): its source, the contact variant feeding the filter, and
  // how long a silent torso IMU is bridged (failsafe.torso_imu_max_age_ms).
  EstimationSettings estimation;
  std::string log_file;           // empty = stderr
  std::string command_log_file;   // per-tick command log (CSV); empty = none
  std::string estimate_log_file;  // per-tick estimate log (CSV); empty = none
  double health_period_s = 1.0;
};

// Reads, parses and validates; relative paths are relative to the config file's folder.
FootdConfig load_footd_config(const std::string &path);
// The same on YAML text already read; `file` names it in errors and anchors relative paths.
FootdConfig parse_footd_config(const std::string &yaml_text, const std::string &file);

}  // namespace sf::host
