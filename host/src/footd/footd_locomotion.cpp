// footd's locomotion step: the command source (scripted profile), the command shaper, and
// the walking controller's contact set, load bounds and contact hints for the WBC.
#include <algorithm>
#include <cstdio>

#include "sf/host/footd.h"

namespace sf::host {
VelocityCommand Footd::wanted_command() const { return live_.active() ? live_.at(t_s_) : cfg_.profile.at(t_s_); }

void Footd::poll_commands() {
  for (int k = 0; k < 8; ++k) {  // at most a few datagrams per tick
    CommandMessage m;
    const char *why = "";
    const int r = endpoint_->poll(m, &why);
    if (r == 0) break;
    if (r < 0) {
      ++commands_refused_;
      log_.log("warn", "command refused: %s", why);
      char text[160];
      const int n = std::snprintf(text, sizeof text, "error %s", why);
      endpoint_->reply(text, static_cast<size_t>(std::max(n, 0)));
      continue;
    }
    if (m.verb == CommandVerb::kModeStandard || m.verb == CommandVerb::kModeTerrainAware) {
      const ControllerMode mode =
          m.verb == CommandVerb::kModeStandard ? ControllerMode::kStandard : ControllerMode::kTerrainAware;
      if (mode != wbc_.mode()) {
        wbc_.set_mode(mode);
        ++health_.mode_switches;
        log_.log("info", "controller mode -> %s (command endpoint)", controller_mode_name(mode));
      }
    } else if (m.verb != CommandVerb::kStatus) {
      if (!live_.active()) log_.log("info", "command endpoint: live commands take over from the profile");
      live_.apply(m, t_s_);
      watchdog_tripped_ = false;
    }
    reply_status();
  }
  if (live_.expired(t_s_) && !watchdog_tripped_) {
    watchdog_tripped_ = true;
    ++watchdog_stops_;
    log_.log("warn", "command watchdog: no velocity command for %.1f s: velocity zeroed", LiveCommand::kWatchdog_s);
  }
}

void Footd::reply_status() {
  char text[512];
  const VelocityCommand &c = shaper_.output();
  const RobotState &s = robot_state();
  const Eigen::Vector3d v_b = s.base_quat_wb.conjugate() * s.base_linvel_w;
  const Eigen::Vector3d w_w = s.base_quat_wb * s.base_angvel_b;
  int n = std::snprintf(text, sizeof text,
                        "status t=%.3f mode=%s gait=%s walk=%d cmd=%.3f,%.3f,%.3f est=%.3f,%.3f,%.3f feet=", t_s_,
                        controller_mode_name(wbc_.mode()), walking_.walking(t_s_) ? "trot" : "stand",
                        wanted_command().walk ? 1 : 0, c.vx_mps, c.vy_mps, c.wz_radps, v_b.x(), v_b.y(), w_w.z());
  for (int leg = 0; leg < kNumLegs && n > 0 && static_cast<size_t>(n) < sizeof text; ++leg) {
    const FootState &f = feet_.foot(leg);
    const char *health = !f.valid ? "stale" : (f.faulted ? "degraded" : "ok");
    const char *phase = walking_.started() ? leg_phase_name(walking_.phase(leg)) : "stance";
    n += std::snprintf(text + n, sizeof text - static_cast<size_t>(n), "%s%s:%s:%s", leg ? "," : "",
                       kLegNames[static_cast<size_t>(leg)], phase, health);
  }
  endpoint_->reply(text, std::min(static_cast<size_t>(std::max(n, 0)), sizeof text - 1));
}

FootSensing Footd::foot_sensing() const {
  // The foot's own estimate (the firmware's hysteresis, or the force itself), fresh each
  // tick: a swinging foot lands when it senses the ground. A foot without usable force data
  // senses nothing, neither contact nor its absence (it lands by the late touch-down
  // extension, or not at all; a saturated F/T carrying kilonewtons is not a lost foothold).
  FootSensing s;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const FootState &f = feet_.foot(leg);
    const size_t i = static_cast<size_t>(leg);
    s.contact[i] = f.senses_load();
    s.free[i] = f.senses_no_load();
    // Slip evidence: the contact/slip estimator's p_slip of the variant the base filter uses.
    s.p_slip[i] = estimation_.contact(estimation_.settings().variant, leg).p_slip;
    // What the WBC asked of it on the last tick (its contact forces are in W).
    s.commanded_n[i] = contacts_.in_contact[i] ? out_.x[lambda_index(leg) + 2] : 0.0;
  }
  return s;
}

WbcReference Footd::motion_reference() {
  if (cfg_.locomotion && !walking_.started() && standing_.settled(t_s_)) {
    walking_.start(model_, standing_.reference(t_s_), t_s_);
    log_.log("info", "locomotion: walking controller on (trot %.2f s, duty %.2f), commands from %s",
             cfg_.walking.gait.period_s, cfg_.walking.gait.duty,
             cfg_.profile.empty() ? "none (standing)" : "the scripted profile");
  }
  if (!walking_.started()) return standing_.reference(t_s_, model_, contacts_.in_contact);
  const bool was_walking = walking_.walking(t_s_);
  const VelocityCommand &cmd = shaper_.update(wanted_command(), 1.0 / cfg_.rate_hz);
  const WalkingOutput &o = walking_.update(model_, cmd, foot_sensing(), t_s_);
  if (walking_.walking(t_s_) != was_walking) {
    log_.log("info", "locomotion: %s", walking_.walking(t_s_) ? "trot" : "stand");
  }
  contacts_.in_contact = o.in_contact;
  contacts_.max_normal_force_n = o.max_normal_force_n;
  contacts_.contact_damping_per_s = o.contact_damping_per_s;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    hints_[i] = o.phase[i] == LegPhase::kStance ? ContactHintValue::kStance : ContactHintValue::kSwing;
  }
  return o.ref;
}

int Footd::format_walk_health(char *buf, size_t size) const {
  if (!cfg_.locomotion) {
    buf[0] = '\0';
    return 0;
  }
  const WalkingCounters &w = walking_.counters();
  const VelocityCommand &c = shaper_.output();
  const Eigen::Vector3d v = model_.com_vel_w();
  const int n = std::snprintf(
      buf, size,
      ", \"walk\": {\"gait\": \"%s\", \"cmd\": [%.3f, %.3f, %.3f], \"com_vel\": [%.3f, %.3f], "
      "\"steps\": %llu, \"early_touchdowns\": %llu, \"late_touchdowns\": %llu, \"slips\": %llu, "
      "\"contact_losses\": %llu, \"stumbles\": %llu, \"centre_timeouts\": %llu, \"commands_refused\": "
      "%llu, \"watchdog_stops\": %llu}",
      walking_.walking(t_s_) ? "trot" : "stand", c.vx_mps, c.vy_mps, c.wz_radps, v.x(), v.y(),
      static_cast<unsigned long long>(w.steps), static_cast<unsigned long long>(w.early_touchdowns),
      static_cast<unsigned long long>(w.late_touchdowns), static_cast<unsigned long long>(w.slips),
      static_cast<unsigned long long>(w.contact_losses), static_cast<unsigned long long>(w.stumbles),
      static_cast<unsigned long long>(w.centre_timeouts), static_cast<unsigned long long>(commands_refused_),
      static_cast<unsigned long long>(watchdog_stops_));
  if (n < 0 || static_cast<size_t>(n) >= size) {  // cut short it would spoil the health line's JSON
    return std::snprintf(buf, size, ", \"walk\": null");
  }
  return n;
}

}  // namespace sf::host
