#include "sf/host/footd.h"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <string>

namespace sf::host {
namespace {

std::unique_ptr<CanLink> open_link(const LinkConfig &l) {
  return l.type == LinkConfig::Type::kBench ? open_bench(l.socket_path) : open_socketcan(l.interface);
}

AnkleLimits ankle_limits(const RobotParams &p) {
  AnkleLimits a;
  a.pitch_max_rad = p.ankle_pitch_max_rad;
  a.roll_max_rad = p.ankle_roll_max_rad;
  return a;
}

constexpr double kHandover_s = 0.25;                         // joint hold -> WBC blend
constexpr double kMaxSurfaceTilt_rad = 65.0 * M_PI / 180.0;  // a sensed normal further off the vertical is none

FootSupervisorSettings supervisor_settings(const FootdConfig &c) {
  FootSupervisorSettings s;
  s.mode = FootMode::kStream;
  s.state_rate_hz = c.feet_state_rate_hz;
  return s;
}

uint64_t monotonic_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000ull + static_cast<uint64_t>(ts.tv_nsec) / 1000ull;
}

}  // namespace

void FootdHealth::record_compute_us(double us) {
  const int bin = std::clamp(static_cast<int>(us / 10.0), 0, kComputeBins - 1);
  ++compute_hist[static_cast<size_t>(bin)];
}

double FootdHealth::compute_percentile_us(double p) const {
  uint64_t total = 0;
  for (uint32_t c : compute_hist) total += c;
  if (total == 0) return 0.0;
  const double want = p * static_cast<double>(total);
  uint64_t seen = 0;
  for (int b = 0; b < kComputeBins; ++b) {
    seen += compute_hist[static_cast<size_t>(b)];
    if (static_cast<double>(seen) >= want) return 10.0 * b + 5.0;
  }
  return 10.0 * kComputeBins;
}

void Logger::log(const char *level, const char *fmt, ...) {
  char msg[2048];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  std::fprintf(out_, "[%10.4f] %-5s %s\n", t_, level, msg);
  std::fflush(out_);
}

Footd::Footd(const FootdConfig &config, Logger &log)
    : cfg_(config),
      log_(log),
      foot_link_(open_link(config.foot_bus)),
      robot_link_(open_link(config.robot_bus)),
      feet_(*foot_link_, config.feet),
      supervisor_(feet_, supervisor_settings(config), this),
      robot_(*robot_link_),
      model_(load_robot_params(config.robot_params_path, config.share_dir)),
      estimation_(config.estimation, model_, log),
      wbc_(model_, config.wbc),
      standing_(config.standing),
      guard_(config.guard),
      shaper_(config.velocity_limits),
      walking_(config.walking, config.wbc.lambda_min_n, model_.params().gravity_mps2) {
  if (!cfg_.command_log_file.empty()) command_log_ = std::make_unique<CommandLog>(cfg_.command_log_file);
  if (cfg_.command_udp_port != 0) {
    endpoint_ = std::make_unique<CommandEndpoint>(cfg_.command_udp_port);
    log_.log("info", "command endpoint: udp 127.0.0.1:%d (vel / walk / stand / mode / status)", cfg_.command_udp_port);
  }
  if (!cfg_.estimate_log_file.empty()) estimate_log_ = std::make_unique<EstimateLog>(cfg_.estimate_log_file);
  const AnkleLimits limits = ankle_limits(model_.params());
  for (DriftCorrector &d : drift_) d = DriftCorrector(limits);
  for (StanceNormalFilter &n : stance_normal_)
    n = StanceNormalFilter(cfg_.stance_normal_tau_s, cfg_.stance_normal_settle_s);
  log_.log("info", "footd: foot bus %s, robot bus %s, %s clock, mode %s, gamma %.2f, solver %s",
           foot_link_->describe().c_str(), robot_link_->describe().c_str(),
           cfg_.clock == LoopClock::kLockstep ? "lockstep" : "wall", controller_mode_name(wbc_.mode()), cfg_.wbc.gamma,
           qp_solver_name(cfg_.wbc.solver));
  log_.log("info", "robot model: %s, %.2f kg", model_.params().urdf_path.c_str(), model_.total_mass_kg());
}

void Footd::apply_requests(FootdControl &control) {
  const int req = control.mode_request.exchange(0);
  if (req == 0) return;
  const ControllerMode m = req == 1 ? ControllerMode::kStandard : ControllerMode::kTerrainAware;
  if (m != wbc_.mode()) {
    wbc_.set_mode(m);
    ++health_.mode_switches;
    log_.log("info", "controller mode -> %s", controller_mode_name(m));
  }
}

void Footd::request_streaming(uint64_t now_us) {
  supervisor_.command_all(now_us);
  streaming_requested_ = true;
}

void Footd::on_foot_event(const FootEvent &e) {
  // Losing or regaining a foot's data is a warning; the rest is the supervision at work.
  const bool warn =
      e.kind == FootEventKind::kStale || e.kind == FootEventKind::kFault || e.kind == FootEventKind::kRebooted;
  log_.log(warn ? "warn" : "info", "foot %s: %s (%s)", kLegNames[static_cast<size_t>(e.leg)], foot_event_name(e.kind),
           e.reason);
}

void Footd::control_tick(uint32_t tick, uint64_t now_us, bool state_ok) {
  const auto t0 = std::chrono::steady_clock::now();
  t_s_ = static_cast<double>(now_us) * 1e-6;
  log_.set_time_s(t_s_);
  if (!streaming_requested_) request_streaming(now_us);
  feet_.drain(now_us);
  supervisor_.update(now_us);
  if (endpoint_) poll_commands();
  bool ok = false;
  // The base state: the estimate from the robot's own sensors (or, for diagnosis, the bench's
  // base-state frames: estimation.base_source), the one source everything below uses. It runs
  // on every tick with robot data, so it sees (and logs) its own inputs' faults and losses.
  if (robot_.any_state_received()) {
    // The contacts the controller expects: all four while standing, the gait's stance legs
    // while walking (the contact estimator's prior).
    std::array<bool, kNumLegs> expected{true, true, true, true};
    if (walking_.started()) {
      for (int leg = 0; leg < kNumLegs; ++leg)
        expected[static_cast<size_t>(leg)] = walking_.phase(leg) == LegPhase::kStance;
    }
    estimation_.update(tick, t_s_, robot_, feet_, expected);
    if (estimate_log_) estimate_log_->record(t_s_, tick, estimation_);
  }
  if (state_ok) {
    VectorQ q;
    VectorV v;
    model_.state_to_qv(robot_state(), q, v);
    wbc_.update_model(q, v);
    update_contacts();
    if (!wbc_active_ && settle(out_.torque_nm) && estimation_.base_ready()) {
      wbc_active_ = true;
      health_.wbc_start_s = t_s_;
      standing_.start(model_, t_s_);
      log_.log("info", "feet down: WBC standing up to %.3f m over %.2f s", cfg_.standing.height_m,
               cfg_.standing.stand_up_duration_s);
    }
    if (wbc_active_) {
      // Sensed normals: the sole's filter orientation, drift-corrected against the shank
      // orientation from leg kinematics (eq. 3-6); its z axis is the surface normal.
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const size_t i = static_cast<size_t>(leg);
        const FootState &f = feet_.foot(leg);
        // A stance's normal filter starts afresh at each touch-down; a tick without a usable
        // normal inside a stance keeps it (restarting would pass the raw normal through again).
        // Walking: last tick's phase (this tick's is decided after the normals); standing: the
        // latched contacts of this tick.
        const bool stance = walking_.started() ? walking_.phase(leg) == LegPhase::kStance : contacts_.in_contact[i];
        if (!stance) stance_normal_[i].reset();
        contacts_.sensed_normal_valid[i] = f.orientation_usable();
        if (!f.orientation_usable()) continue;
        const DriftResult dr = drift_[i].update(Eigen::Quaterniond(model_.leg(leg).r_ws), f.q_w1f);
        if (dr.status == DriftStatus::kCorrected) ++health_.drift_corrections[i];
        contacts_.sensed_normal_w[i] = dr.q_wf * Eigen::Vector3d::UnitZ();
        contacts_.sensed_q_wf[i] = dr.q_wf;
        // No surface to stand on lies this far off the vertical: the foot is in the air with
        // its ankle at a stop or flipped (measured on the stones: a stance foot that had slid
        // off reported normals sideways and downwards, and the WBC pulled on the ground with
        // 0.8 kN through them). The stones' flanks reach 57 deg.
        const bool implausible = contacts_.sensed_normal_w[i].z() < std::cos(kMaxSurfaceTilt_rad);
        if (implausible && !normal_rejected_[i]) {
          ++health_.normals_rejected;
          log_.log("warn", "%s: sensed normal %.0f deg off the vertical: no surface's, the plane's used", kLegNames[i],
                   std::acos(std::clamp(contacts_.sensed_normal_w[i].z(), -1.0, 1.0)) * 180.0 / M_PI);
        }
        normal_rejected_[i] = implausible;
        if (implausible) {
          contacts_.sensed_normal_valid[i] = false;  // the WBC uses the plane's
        } else {
          contacts_.sensed_normal_w[i] = stance_normal_[i].update(contacts_.sensed_normal_w[i], 1.0 / cfg_.rate_hz);
        }
      }
      ref_ = motion_reference();
      ok = wbc_.solve(contacts_, ref_, out_);
      if (ok && out_.contact_motion_relaxed) ++health_.contact_motion_relaxed_ticks;
      // Hand over from the joint hold to the WBC gradually, so the contact forces are not
      // redistributed in one step (which the feet answer with a slip).
      const double alpha = std::clamp((t_s_ - health_.wbc_start_s) / kHandover_s, 0.0, 1.0);
      if (ok && alpha < 1.0) {
        std::array<double, kNumJoints> hold{};
        settle_torques(hold);
        for (size_t k = 0; k < hold.size(); ++k) {
          out_.torque_nm[k] = alpha * out_.torque_nm[k] + (1.0 - alpha) * hold[k];
        }
      }
    } else {
      ok = true;  // settle torques are in out_.torque_nm
    }
  } else {
    ++health_.incomplete_state_ticks;
  }
  const GuardedCommand &cmd = guard_.filter(ok, out_.torque_nm);
  if (command_log_)
    command_log_->record(t_s_, tick, wbc_active_, ok, wbc_.mode(), contacts_, ref_, out_, wbc_.hqp(), cmd.torque_nm,
                         model_, feet_);
  robot_.send_torques(tick, cmd.torque_nm, cmd.damping());
  feet_.contact_hint(hints_);
  if (tick % 4 == 0) feet_.time_sync(now_us);  // 100 Hz
  ++health_.ticks;
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  health_.compute_us_sum += us;
  health_.record_compute_us(us);
  if (us > health_.compute_us_max) health_.compute_us_max = us;
  if (t_s_ >= next_health_s_) {
    log_health();
    next_health_s_ = t_s_ + cfg_.health_period_s;
  }
}

void Footd::update_contacts() {
  // Contact from the feet (the firmware's force hysteresis, or the wrench itself). While
  // standing, a foot that has touched down stays a contact (latched): re-classifying it on
  // every light moment makes the WBC alternate lambda = 0 and no-motion constraints, and
  // the robot bounces. So a foot whose force data goes stale or faulty later keeps the
  // contact the estimate has for it. A foot never heard from (or never with usable force
  // data) is not a contact: nothing says it carries load.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    const FootState &f = feet_.foot(leg);
    if (f.senses_load()) touched_down_[i] = true;
    contacts_.in_contact[i] = touched_down_[i];
  }
}

void Footd::settle_torques(std::array<double, kNumJoints> &torque_nm) const {
  const RobotState &s = robot_.state();
  const double limit = cfg_.wbc.torque_limit_nm;
  for (size_t k = 0; k < static_cast<size_t>(kNumJoints); ++k) {
    const double t = cfg_.standing.settle_kp_nm_per_rad * (hold_q_[k] - s.joint_pos_rad[k]) -
                     cfg_.standing.settle_kd_nms_per_rad * s.joint_vel_radps[k];
    torque_nm[k] = std::clamp(t, -limit, limit);
  }
}

bool Footd::settle(std::array<double, kNumJoints> &torque_nm) {
  const RobotState &s = robot_.state();
  if (!settle_started_) {
    settle_started_ = true;
    settle_t0_s_ = t_s_;
    hold_q_ = s.joint_pos_rad;
    log_.log("info", "settling: joints held (kp %.0f Nm/rad, kd %.1f Nms/rad) until all feet are down",
             cfg_.standing.settle_kp_nm_per_rad, cfg_.standing.settle_kd_nms_per_rad);
  }
  settle_torques(torque_nm);
  const double elapsed = t_s_ - settle_t0_s_;
  bool all_down = true;
  for (int leg = 0; leg < kNumLegs; ++leg) all_down = all_down && contacts_.in_contact[static_cast<size_t>(leg)];
  return (all_down && elapsed >= cfg_.standing.settle_min_s) || elapsed >= cfg_.standing.settle_max_s;
}

void Footd::log_health() {
  const GuardCounters &g = guard_.counters();
  const FootSupervisorCounters fs = supervisor_.totals();
  char feet[96], walk[320];
  format_walk_health(walk, sizeof walk);
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const FootState &f = feet_.foot(leg);
    // ok: all data usable; degraded: fresh but a fault spoils some of it; stale: silent.
    const char *state = !f.valid ? "stale" : (f.faulted ? "degraded" : "ok");
    n += std::snprintf(feet + n, sizeof feet - static_cast<size_t>(n), "%s%s:%s", leg ? " " : "",
                       kLegNames[static_cast<size_t>(leg)], state);
  }
  char est[640];
  format_estimation_health(est, sizeof est);
  log_.log("info",
           "health {\"ticks\": %llu, \"mode\": \"%s\", \"command\": \"%s\", \"failed_solves\": %llu, "
           "\"held_ticks\": %llu, \"damping_ticks\": %llu, \"incomplete_state\": %llu, "
           "\"bridged_state\": %llu, \"state_losses\": %llu, \"normals_rejected\": %llu, "
           "\"relaxed_ticks\": %llu, "
           "\"decode_errors\": %llu, \"compute_us_mean\": %.1f, \"compute_us_max\": %.1f, "
           "\"compute_us_median\": %.0f, \"compute_us_p99\": %.0f, "
           "\"feet\": \"%s\", \"foot_events\": {\"stale\": %llu, \"faults\": %llu, \"reboots\": %llu, "
           "\"recommands\": %llu, \"clear_faults\": %llu, \"counter_reports\": %llu}%s, \"estimator\": %s}",
           static_cast<unsigned long long>(health_.ticks), controller_mode_name(wbc_.mode()),
           command_mode_name(guard_.mode()), static_cast<unsigned long long>(g.failed_solves),
           static_cast<unsigned long long>(g.held_ticks), static_cast<unsigned long long>(g.damping_ticks),
           static_cast<unsigned long long>(health_.incomplete_state_ticks),
           static_cast<unsigned long long>(health_.bridged_state_ticks),
           static_cast<unsigned long long>(health_.state_loss_events),
           static_cast<unsigned long long>(health_.normals_rejected),
           static_cast<unsigned long long>(health_.contact_motion_relaxed_ticks),
           static_cast<unsigned long long>(feet_.decoder().counters().total_errors() +
                                           robot_.decoder().counters().total_errors()),
           health_.ticks ? health_.compute_us_sum / static_cast<double>(health_.ticks) : 0.0, health_.compute_us_max,
           health_.compute_percentile_us(0.5), health_.compute_percentile_us(0.99), feet,
           static_cast<unsigned long long>(fs.stale), static_cast<unsigned long long>(fs.faults),
           static_cast<unsigned long long>(fs.reboots), static_cast<unsigned long long>(fs.recommands),
           static_cast<unsigned long long>(fs.clear_faults), static_cast<unsigned long long>(fs.counter_reports), walk,
           est);
}

int Footd::format_estimation_health(char *buf, size_t size) const {
  const StateEstimation &e = estimation_;
  const BaseEstimator &f = e.filter();
  const BaseEstimatorCounters &c = f.counters();
  uint64_t rejected = 0;
  for (uint64_t r : c.imu_rejected) rejected += r;
  char legs[160];
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    n += std::snprintf(legs + n, sizeof legs - static_cast<size_t>(n), "%s%s:%s/%s", leg ? " " : "",
                       kLegNames[static_cast<size_t>(leg)],
                       leg_contact_state_name(e.contact(ContactVariant::kFootSensor, leg).state),
                       leg_contact_state_name(e.contact(ContactVariant::kKinematicsOnly, leg).state));
  }
  const EstimateError &err = e.error();
  char vs_bus[200] = "null";
  if (err.known) {
    std::snprintf(vs_bus, sizeof vs_bus,
                  "{\"position_m\": %.4f, \"yaw_deg\": %.3f, \"tilt_deg\": %.3f, \"velocity_mps\": %.4f}",
                  err.position_m, err.yaw_rad * 180.0 / M_PI, err.tilt_rad * 180.0 / M_PI, err.velocity_mps);
  }
  return std::snprintf(buf, size,
                       "{\"source\": \"%s\", \"initialised\": %s, \"imu_lost\": %s, \"contacts_fs_ko\": \"%s\", "
                       "\"updates\": %llu, \"gated\": %llu, \"reanchored\": %llu, \"imu_rejected\": %llu, "
                       "\"imu_missing\": %llu, \"imu_losses\": %llu, \"encoder_jumps\": %llu, \"yaw_sd_deg\": %.3f, "
                       "\"position_sd_m\": %.4f, \"vs_bus_base_state\": %s}",
                       base_source_name(e.settings().source), f.initialised() ? "true" : "false",
                       e.imu_lost() ? "true" : "false", legs, static_cast<unsigned long long>(c.updates),
                       static_cast<unsigned long long>(c.gated), static_cast<unsigned long long>(c.reanchored),
                       static_cast<unsigned long long>(rejected),
                       static_cast<unsigned long long>(e.counters().imu_missing_ticks),
                       static_cast<unsigned long long>(e.counters().imu_losses),
                       static_cast<unsigned long long>(e.counters().encoder_jumps), f.yaw_sd_rad() * 180.0 / M_PI,
                       f.position_sd_m(), vs_bus);
}

bool Footd::robot_state_usable(uint32_t tick) {
  const char *joint_oldest = nullptr, *base_oldest = nullptr;
  const uint32_t joint_age = robot_.joint_state_age_ticks(tick, &joint_oldest);
  // The base comes from the torso IMU (estimate) or from the bench's base-state frames (bus).
  const bool from_bus = cfg_.estimation.source == BaseSource::kBus;
  uint32_t base_age = 0;
  if (from_bus) {
    base_age = robot_.base_state_age_ticks(tick, &base_oldest);
  } else {
    base_age = robot_.torso_imu_age_ticks(tick);
    base_oldest = proto::TorsoImu::kName;
  }
  const uint32_t base_limit = from_bus ? cfg_.base_state_max_age_ticks : cfg_.estimation.imu_max_age_ticks;
  if (joint_age > 0 || base_age > 0) ++health_.incomplete_state_ticks;
  const bool joints_ok = joint_age <= cfg_.joint_state_max_age_ticks;
  const bool base_fresh = base_age <= base_limit;
  // The estimate itself may be unusable though its inputs are fresh: its attitude after a
  // torso IMU gap, until the legs and gravity have brought it back.
  const bool estimate_ok = from_bus || !estimation_.base_degraded();
  const bool usable = joints_ok && base_fresh && estimate_ok;
  if ((joint_age > 0 || base_age > 0) && usable) ++health_.bridged_state_ticks;
  // Before the first usable state there is nothing to lose; after it, losing it is an event.
  if (!usable && had_state_ && !state_lost_) {
    ++health_.state_loss_events;
    if (joints_ok && base_fresh) {
      log_.log("warn",
               "robot state lost: base estimate not converged (tilt sd %.2f deg, limit %.2f deg): "
               "safe mode (hold, then damping)",
               estimation_.filter().tilt_sd_rad() * 180.0 / M_PI, cfg_.estimation.degraded_tilt_sd_rad * 180.0 / M_PI);
    }
    const uint32_t age = joints_ok ? base_age : joint_age;
    char how[32];
    if (age == UINT32_MAX) {
      std::snprintf(how, sizeof how, "missing");
    } else {
      std::snprintf(how, sizeof how, "%u ticks old", age);
    }
    if (!joints_ok || !base_fresh)
      log_.log("warn", "robot state lost: %s %s (limit %u ticks): safe mode (hold, then damping)",
               joints_ok ? base_oldest : joint_oldest, how, joints_ok ? base_limit : cfg_.joint_state_max_age_ticks);
  } else if (usable && state_lost_) {
    log_.log("info", "robot state back");
  }
  state_lost_ = !usable && had_state_;
  had_state_ = had_state_ || usable;
  return usable;
}

int Footd::run(FootdControl &control) {
  // On the wall clock the feet are told to stream right away. In lockstep the same command
  // goes out inside the first tick (control_tick), so the bench receives every host frame
  // at a tick boundary and a run does not depend on how fast footd started.
  if (cfg_.clock != LoopClock::kLockstep) request_streaming(0);
  const int rc = cfg_.clock == LoopClock::kLockstep ? run_lockstep(control) : run_wall_clock(control);
  log_health();
  return rc;
}

int Footd::run_lockstep(FootdControl &control) {
  const int slice_ms = 50;  // wake up this often to notice SIGINT/SIGTERM while waiting
  while (!control.stop.load()) {
    LockstepTick t;
    double waited_s = 0.0;
    BusWait w = BusWait::kTimeout;
    while (!control.stop.load() && (w = robot_.wait_for_sync(slice_ms, t)) == BusWait::kTimeout) {
      waited_s += slice_ms * 1e-3;
      if (cfg_.sync_timeout_s > 0.0 && waited_s >= cfg_.sync_timeout_s) {
        log_.log("error", "no LockstepSync from the bench for %.1f s (after tick count %llu): giving up", waited_s,
                 static_cast<unsigned long long>(health_.ticks));
        return 1;
      }
    }
    if (control.stop.load()) break;
    if (w == BusWait::kEnded) {
      log_.log(robot_.end_complete() ? "info" : "error", "the bench ended the run (%s) after %llu ticks",
               robot_.end_complete() ? "complete" : "aborted", static_cast<unsigned long long>(health_.ticks));
      return robot_.end_complete() ? 0 : 3;
    }
    if (w == BusWait::kClosed) {
      log_.log("error", "the robot bus closed without LockstepEnd after %llu ticks: the bench died",
               static_cast<unsigned long long>(health_.ticks));
      return 3;
    }
    apply_requests(control);
    control_tick(t.tick, t.sim_time_us, robot_state_usable(t.tick));
    robot_.send_done(t.tick);
    if (cfg_.run_for_s > 0.0 && t_s_ >= cfg_.run_for_s) break;
  }
  log_.log("info", "stopping after %llu ticks", static_cast<unsigned long long>(health_.ticks));
  return 0;
}

int Footd::run_wall_clock(FootdControl &control) {
  const uint64_t period_ns = static_cast<uint64_t>(1e9 / cfg_.rate_hz);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  const uint64_t start_us = monotonic_us();
  uint32_t tick = 0;
  uint64_t overruns = 0;
  while (!control.stop.load()) {
    apply_requests(control);
    robot_.drain();
    control_tick(tick++, monotonic_us() - start_us, robot_.any_state_received());
    if (cfg_.run_for_s > 0.0 && t_s_ >= cfg_.run_for_s) break;
    next.tv_nsec += static_cast<long>(period_ns);
    while (next.tv_nsec >= 1000000000L) {
      next.tv_nsec -= 1000000000L;
      ++next.tv_sec;
    }
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (now.tv_sec > next.tv_sec || (now.tv_sec == next.tv_sec && now.tv_nsec > next.tv_nsec)) {
      ++overruns;  // late: do not try to catch up with a burst of ticks
      next = now;
    } else {
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
    }
  }
  // Leave the drives in damping rather than at the last torque.
  std::array<double, kNumJoints> zero{};
  robot_.send_torques(tick, zero, true);
  log_.log("info", "stopping after %llu ticks (%llu overruns); drives set to damping",
           static_cast<unsigned long long>(health_.ticks), static_cast<unsigned long long>(overruns));
  return 0;
}

}  // namespace sf::host
