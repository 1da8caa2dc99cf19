// The controller daemon's loop: links -> foot driver / robot bus -> drift correction ->
// standing reference -> WBC -> command guard -> torques. Lockstep with the bench (one
// LockstepSync per 2.5 ms of simulated time, answered by JointTorqueCmd x4 + LockstepDone)
// or paced by the wall clock at 400 Hz on hardware.
#pragma once

#include <array>
#include <atomic>
#include <cstdio>
#include <memory>

#include "sf/host/can_link.h"
#include "sf/host/command_endpoint.h"
#include "sf/host/command_log.h"
#include "sf/host/command_guard.h"
#include "sf/host/drift_correction.h"
#include "sf/host/estimate_log.h"
#include "sf/host/foot_driver.h"
#include "sf/host/foot_supervisor.h"
#include "sf/host/footd_config.h"
#include "sf/host/robot_bus.h"
#include "sf/host/standing.h"
#include "sf/host/stance_normal.h"
#include "sf/host/velocity_command.h"
#include "sf/host/walking.h"
#include "sf/host/state_estimation.h"
#include "sf/host/wbc.h"

namespace sf::host {

// Line logger: "<time> <level> <message>", formatted into a stack buffer (no heap).
class Logger {
 public:
  explicit Logger(std::FILE *out) : out_(out) {}
  void set_time_s(double t) { t_ = t; }
  void log(const char *level, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

 private:
  std::FILE *out_;
  double t_ = 0.0;
};

struct FootdHealth {
  uint64_t ticks = 0;
  uint64_t incomplete_state_ticks = 0;  // a tick without all robot-state frames of that tick
  uint64_t bridged_state_ticks = 0;     // ... run on frames up to robot_state_max_age old
  uint64_t state_loss_events = 0;       // the state got older than that (safe mode)
  uint64_t mode_switches = 0;
  double wbc_start_s = -1.0;  // when the settle phase handed over (-1: not yet)
  double compute_us_max = 0.0;
  double compute_us_sum = 0.0;
  std::array<uint64_t, kNumLegs> drift_corrections{};
  uint64_t contact_motion_relaxed_ticks = 0;  // WBC ticks solved by the relaxed hierarchy (wbc.h)
  uint64_t normals_rejected = 0;  // onsets of a foot's sensed normal too far off the vertical to be a surface's
  // Tick compute times in 10 us bins (the last: 20 ms and more), for the median and p99.
  static constexpr int kComputeBins = 2001;
  std::array<uint32_t, kComputeBins> compute_hist{};
  void record_compute_us(double us);
  double compute_percentile_us(double p) const;  // bin centre; 0 before any tick
};

// Requests from signal handlers, read once per tick.
struct FootdControl {
  std::atomic<bool> stop{false};
  std::atomic<int> mode_request{0};  // 0 none, 1 standard, 2 terrain_aware
};

class Footd : private FootEventSink {
 public:
  // Opens both links and loads the robot model; throws LinkError / ConfigError.
  Footd(const FootdConfig &config, Logger &log);
  // Runs until stopped, the bench ends the run, or run_for_s; returns the exit status
  // (0 clean: stopped, run_for_s, or LockstepEnd "complete"; 1 bench hung / link failure;
  // 3 the bench died: the robot bus closed without LockstepEnd, or it ended "aborted").
  int run(FootdControl &control);

  const FootdHealth &health() const { return health_; }
  const CommandGuard &guard() const { return guard_; }
  const FootDriver &feet() const { return feet_; }
  const FootSupervisor &supervisor() const { return supervisor_; }
  const StateEstimation &estimation() const { return estimation_; }
  ControllerMode mode() const { return wbc_.mode(); }

 private:
  int run_lockstep(FootdControl &control);
  int run_wall_clock(FootdControl &control);
  void request_streaming(uint64_t now_us);
  void on_foot_event(const FootEvent &e) override;
  void control_tick(uint32_t tick, uint64_t now_us, bool state_ok);
  void update_contacts();
  bool settle(std::array<double, kNumJoints> &torque_nm);  // true when the WBC may take over
  void settle_torques(std::array<double, kNumJoints> &torque_nm) const;
  void apply_requests(FootdControl &control);
  void log_health();
  int format_estimation_health(char *buf, size_t size) const;
  bool robot_state_usable(uint32_t tick);
  // The robot state the controller runs on: the one switch point of its source. Today the
  // robot bus's JointState + BaseStatePose/Twist (the bench's stand-in for the torso IMU and
  // a state estimator); the base state estimator (issue 11) takes its place here.
  // The one source of the controller's robot state: the estimate (estimation.base_source).
  const RobotState &robot_state() const { return estimation_.control_state(); }
  // Locomotion (footd_locomotion.cpp): the motion reference of this tick, standing or
  // walking; while walking it also sets the contact set, load bounds and contact hints.
  WbcReference motion_reference();
  VelocityCommand wanted_command() const;
  FootSensing foot_sensing() const;
  int format_walk_health(char *buf, size_t size) const;
  void poll_commands();  // the live command endpoint, every tick
  void reply_status();

  FootdConfig cfg_;
  Logger &log_;
  std::unique_ptr<CanLink> foot_link_, robot_link_;
  FootDriver feet_;
  FootSupervisor supervisor_;
  RobotBus robot_;
  RobotModel model_;
  StateEstimation estimation_;  // after model_: it reads the IMU's mount from it
  WholeBodyController wbc_;
  StandingController standing_;
  CommandGuard guard_;
  CommandShaper shaper_;
  WalkingController walking_;
  std::unique_ptr<CommandEndpoint> endpoint_;  // command.udp_port; null when off
  LiveCommand live_;
  uint64_t commands_refused_ = 0, watchdog_stops_ = 0;
  bool watchdog_tripped_ = false;
  std::array<ContactHintValue, kNumLegs> hints_{ContactHintValue::kStance, ContactHintValue::kStance,
                                                ContactHintValue::kStance, ContactHintValue::kStance};
  std::array<DriftCorrector, kNumLegs> drift_;
  std::array<StanceNormalFilter, kNumLegs> stance_normal_;  // the normals the WBC uses
  std::array<bool, kNumLegs> normal_rejected_{};  // last tick's sensed normal was none (health: normals_rejected)
  ContactInput contacts_;
  std::array<bool, kNumLegs> touched_down_{};  // latched stance since standing started
  // Settle phase (joint PD hold) before the WBC.
  bool wbc_active_ = false;
  bool streaming_requested_ = false;  // FootCommand set_mode(stream) sent to all feet
  bool settle_started_ = false;
  double settle_t0_s_ = 0.0;
  std::array<double, kNumJoints> hold_q_{};
  WbcReference ref_;  // the motion reference of the last WBC tick
  WbcOutput out_;
  std::unique_ptr<CommandLog> command_log_;    // log.command_file; null when off
  std::unique_ptr<EstimateLog> estimate_log_;  // log.estimate_file; null when off
  FootdHealth health_;
  double next_health_s_ = 0.0;
  bool had_state_ = false, state_lost_ = false;
  double t_s_ = 0.0;
};

}  // namespace sf::host
