#include "sf/host/walking.h"

#include <algorithm>
#include <cmath>

namespace sf::host {
namespace {

Eigen::Matrix2d rot2(double yaw) {
  Eigen::Matrix2d r;
  r << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return r;
}

double wrap_pi(double a) { return std::atan2(std::sin(a), std::cos(a)); }

double yaw_of(const Eigen::Matrix3d &r) { return std::atan2(r(1, 0), r(0, 0)); }

// The leg's joints' speed limits (HAA, HFE, KFE).
Eigen::Vector3d leg_speed_limits(const RobotModel &model, int leg) {
  Eigen::Vector3d v;
  for (int k = 0; k < kJointsPerLeg; ++k)
    v(k) = model.joint_limits().velocity_radps[static_cast<size_t>(leg * kJointsPerLeg + k)];
  return v;
}

}  // namespace

const char *leg_phase_name(LegPhase p) {
  switch (p) {
    case LegPhase::kStance: return "stance";
    case LegPhase::kSwing: return "swing";
    case LegPhase::kLate: return "late";
  }
  return "?";
}

WalkingController::WalkingController(const WalkingSettings &s, double lambda_min_n, double gravity_mps2)
    : s_(s), lambda_min_n_(lambda_min_n), gravity_(gravity_mps2), gait_(s.gait) {}

void WalkingController::start(const RobotModel &model, const WbcReference &stand, double t_s) {
  const Eigen::Matrix3d r = stand.base_quat_wb.toRotationMatrix();
  yaw_ = yaw_of(r);
  const Eigen::Matrix3d no_yaw = Eigen::AngleAxisd(-yaw_, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r;
  pitch_ = std::asin(std::clamp(-no_yaw(2, 0), -1.0, 1.0));
  roll_ = std::atan2(no_yaw(2, 1), no_yaw(2, 2));
  com_xy_ = stand.com_pos_w.head<2>();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Leg &l = legs_[static_cast<size_t>(leg)];
    l = Leg{};
    l.foothold = model.leg(leg).ankle_pos_w;
  }
  const Eigen::Vector2d centre = footholds_centre();
  const Eigen::Matrix2d r_yaw_t = rot2(yaw_).transpose();
  stand_offset_b_ = r_yaw_t * (com_xy_ - centre);
  for (Leg &l : legs_) l.nominal_b = r_yaw_t * (l.foothold.head<2>() - centre);
  walk_requested_s_ = -1.0;
  fit_terrain();
  stand_height_m_ = stand.com_pos_w.z() - terrain_z(com_xy_);
  height_m_ = stand_height_m_;
  last_t_s_ = t_s;
  started_ = true;
}

void WalkingController::start(const RobotModel &model, double t_s) {
  WbcReference here;
  here.com_pos_w = model.com_w();
  here.base_quat_wb = Eigen::Quaterniond(model.r_wb());
  start(model, here, t_s);
}

void WalkingController::fit_terrain() {
  // Least-squares plane z = a x + b y + c through the four last footholds; with a
  // degenerate layout, a level plane at their mean height.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  double mean_z = 0.0;
  for (const Leg &l : legs_) {
    const Eigen::Vector3d a(l.foothold.x(), l.foothold.y(), 1.0);
    ata += a * a.transpose();
    atb += a * l.foothold.z();
    mean_z += l.foothold.z() / kNumLegs;
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(ata);
  if (lu.rank() == 3 && std::abs(ata.determinant()) > 1e-8) {
    terrain_ = lu.solve(atb);
  } else {
    terrain_ = Eigen::Vector3d(0.0, 0.0, mean_z);
  }
}

Eigen::Vector2d WalkingController::footholds_centre() const {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Leg &l : legs_) centre += l.foothold.head<2>() / kNumLegs;
  return centre;
}

void WalkingController::start_gait_when_centred(const RobotModel &model, const VelocityCommand &cmd, double t_s) {
  if (!cmd.walk) {
    walk_requested_s_ = -1.0;
    if (gait_.walking(t_s)) gait_.request_stop(t_s);
    return;
  }
  if (gait_.walking(t_s)) return;
  if (walk_requested_s_ < 0.0) walk_requested_s_ = t_s;
  const Eigen::Vector2d centre = footholds_centre();
  const bool centred = (model.com_w().head<2>() - centre).norm() < s_.centre_tolerance_m;
  const bool timed_out = t_s - walk_requested_s_ >= s_.centre_timeout_s;
  if (!centred && !timed_out) return;
  if (!centred) ++counters_.centre_timeouts;
  walk_requested_s_ = -1.0;
  gait_.start(t_s);
}

double WalkingController::terrain_z(const Eigen::Vector2d &xy) const {
  return terrain_.x() * xy.x() + terrain_.y() * xy.y() + terrain_.z();
}

void WalkingController::integrate_base(const RobotModel &model, const VelocityCommand &cmd, double dt_s) {
  const Eigen::Vector2d com_meas = model.com_w().head<2>();
  if (gait_.walking(last_t_s_)) {
    wz_cmd_ = cmd.wz_radps;
    yaw_ = wrap_pi(yaw_ + wz_cmd_ * dt_s);
    v_cmd_w_ = rot2(yaw_) * Eigen::Vector2d(cmd.vx_mps, cmd.vy_mps);
    com_xy_ += v_cmd_w_ * dt_s;
  } else {
    // Standing: the CoM returns to its stance offset over the footholds' centre, slowly; to
    // the centre itself when a trot is to start.
    wz_cmd_ = 0.0;
    v_cmd_w_.setZero();
    const Eigen::Vector2d centre = footholds_centre();
    const Eigen::Vector2d goal = walk_requested_s_ >= 0.0 ? centre : (centre + rot2(yaw_) * stand_offset_b_).eval();
    const Eigen::Vector2d d = goal - com_xy_;
    const double max_step = 0.05 * dt_s;  // m per tick at 0.05 m/s
    com_xy_ += d.norm() > max_step ? (d * (max_step / d.norm())).eval() : d;
  }
  // Leash: the reference stays near the measured state.
  const Eigen::Vector2d lead = com_xy_ - com_meas;
  if (lead.norm() > s_.leash_m) com_xy_ = com_meas + lead * (s_.leash_m / lead.norm());
  const double yaw_meas = yaw_of(model.r_wb());
  const double yaw_lead = wrap_pi(yaw_ - yaw_meas);
  if (std::abs(yaw_lead) > s_.yaw_leash_rad) yaw_ = wrap_pi(yaw_meas + std::copysign(s_.yaw_leash_rad, yaw_lead));
  // Attitude: the terrain plane's tilt in the yaw frame, low-passed and limited.
  const Eigen::Vector3d n_w = Eigen::Vector3d(-terrain_.x(), -terrain_.y(), 1.0).normalized();
  const Eigen::Vector3d n = Eigen::AngleAxisd(-yaw_, Eigen::Vector3d::UnitZ()) * n_w;
  const double pitch_target = std::clamp(std::atan2(n.x(), n.z()), -s_.max_tilt_rad, s_.max_tilt_rad);
  const double roll_target = std::clamp(std::asin(std::clamp(-n.y(), -1.0, 1.0)), -s_.max_tilt_rad, s_.max_tilt_rad);
  const double a = std::clamp(dt_s / std::max(s_.attitude_tau_s, 1e-3), 0.0, 1.0);
  pitch_ += a * (pitch_target - pitch_);
  roll_ += a * (roll_target - roll_);
  // Height: the walking height while trotting, the stand's while standing.
  const double height_goal_m = gait_.walking(last_t_s_) ? s_.height_m : stand_height_m_;
  const double max_dz = s_.height_rate_mps * dt_s;
  height_m_ += std::clamp(height_goal_m - height_m_, -max_dz, max_dz);
}

Eigen::Vector3d WalkingController::plan_foothold(int leg, const RobotModel &model, double remaining_s) const {
  const Leg &l = legs_[static_cast<size_t>(leg)];
  // Where the hip's nominal stance point will be at touch-down.
  const double yaw_td = yaw_ + wz_cmd_ * remaining_s;
  const Eigen::Vector2d com_td = com_xy_ + v_cmd_w_ * remaining_s;
  const Eigen::Vector2d r_w = rot2(yaw_td) * l.nominal_b;
  const Eigen::Vector2d hip = com_td + r_w;
  // The hip's commanded velocity includes the turn: v + wz x r.
  const Eigen::Vector2d v_hip_cmd = v_cmd_w_ + wz_cmd_ * Eigen::Vector2d(-r_w.y(), r_w.x());
  const Eigen::Vector2d v_err = model.com_vel_w().head<2>() - v_cmd_w_;
  Eigen::Vector3d p = raibert_foothold(Eigen::Vector3d(hip.x(), hip.y(), 0.0), v_hip_cmd, v_hip_cmd + v_err,
                                       gait_.stance_duration_s(), height_m_, gravity_, s_.foothold);
  p.z() = terrain_z(p.head<2>()) - s_.touchdown_lead_m;
  return p;
}

bool WalkingController::others_stand(int leg, double t_s, double loaded_for_s) const {
  for (int other = 0; other < kNumLegs; ++other) {
    const Leg &o = legs_[static_cast<size_t>(other)];
    if (other != leg && TrotGait::offset(other) != TrotGait::offset(leg) &&
        (o.phase != LegPhase::kStance || t_s - o.touchdown_t_s < loaded_for_s)) {
      return false;
    }
  }
  return true;
}

void WalkingController::update_leg(int leg, const RobotModel &model, const FootSensing &feet, double t_s) {
  const size_t i = static_cast<size_t>(leg);
  Leg &l = legs_[i];
  const bool sensed = feet.contact[i];
  const double p_slip = feet.p_slip[i];
  const LegSchedule sch = gait_.leg(leg, t_s);
  const LegKinematics &k = model.leg(leg);
  WbcReference &r = out_.ref;
  const auto land = [&](bool early) {
    l.phase = LegPhase::kStance;
    l.foothold = k.ankle_pos_w;
    l.touchdown_t_s = t_s;
    l.unload_t0_s = -1.0;
    if (early) ++counters_.early_touchdowns;
    fit_terrain();
  };
  switch (l.phase) {  // lift-off and stumbles (a new swing from here)
    case LegPhase::kStance: {
      // Lost foothold: loaded, not about to lift, given a share of the robot's weight when it
      // went free, and sensing itself free for contact_lost_s since. (A foot the other pair
      // relieves near the end of its stance senses under 20 N while on the ground: as lost, in
      // the tube it reached down instead of stepping, 3/4 of the losses there, measured. Once
      // free, the WBC's own answer to the missing foot, which may drop its force to lambda_min
      // for a tick, does not restart the count.)
      const bool needed = feet.commanded_n[i] > s_.contact_lost_min_n;
      const bool counting = l.free_since_s >= 0.0;
      if (s_.contact_lost_s > 0.0 && feet.free[i] && (needed || counting) && l.unload_t0_s < 0.0 &&
          t_s - l.touchdown_t_s > s_.load_s) {
        if (!counting) l.free_since_s = t_s;
        if (t_s - l.free_since_s >= s_.contact_lost_s) {
          l.phase = LegPhase::kLate;  // reach down from here until it senses the ground
          l.target = k.ankle_pos_w;
          l.planned_end_s = t_s;
          l.late_counted = true;  // not a late touch-down
          l.free_since_s = -1.0;
          ++counters_.contact_losses;
          break;
        }
      } else {
        l.free_since_s = -1.0;
      }
      // Unload first, and only once the other diagonal pair carries the robot (a late
      // partner postpones the step: lifting would leave it on fewer than two feet).
      // The swing due is the schedule's next one: a foot that touched down early, inside its
      // scheduled swing, stands until then (unloading it at once held it at lambda_min for
      // its whole stance, and its diagonal partner then lifted with nothing under it).
      const LegSchedule next = gait_.leg(leg, t_s + s_.unload_s);
      const double next_swing_start_s = t_s + s_.unload_s - next.phase * next.duration_s;
      const bool lift_due = next.swing && next_swing_start_s > l.touchdown_t_s && t_s - l.touchdown_t_s > s_.load_s;
      if (lift_due && l.unload_t0_s < 0.0 && others_stand(leg, t_s, s_.load_s)) l.unload_t0_s = t_s;
      // An unloaded foot whose swing is no longer due (the schedule moved on), or whose
      // partners stopped carrying the robot while it unloaded (a lost foothold), is loaded again.
      if (l.unload_t0_s >= 0.0 &&
          ((t_s - l.unload_t0_s >= s_.unload_s && !sch.swing) || !others_stand(leg, t_s, 0.0))) {
        l.unload_t0_s = -1.0;
        l.touchdown_t_s = t_s;  // reloaded over load_s like a touch-down
      }
      if (l.unload_t0_s >= 0.0 && t_s - l.unload_t0_s >= s_.unload_s && sch.swing) {
        l.stumbles = 0;
        begin_swing(leg, model, k.ankle_pos_w, t_s, sch.remaining_s);  // lift off
        ++counters_.steps;
      }
      break;
    }
    case LegPhase::kSwing:
    case LegPhase::kLate:
      if (stumbled(l, k.ankle_pos_w, sensed)) {
        ++l.stumbles;
        ++counters_.stumbles;
        const Eigen::Vector2d step = (l.target - l.liftoff).head<2>().normalized();
        l.stumble_dir = step;
        l.phase = LegPhase::kSwing;
        l.stumble_from = k.ankle_pos_w;
        l.stumble_to = k.ankle_pos_w + Eigen::Vector3d(-s_.stumble_back_m * step.x(), -s_.stumble_back_m * step.y(),
                                                       s_.stumble_raise_m * l.stumbles);
        l.stumble_t0_s = t_s;
      }
      break;
  }
  switch (l.phase) {
    case LegPhase::kStance: break;
    case LegPhase::kSwing: {
      if (l.stumble_t0_s >= 0.0) {  // retracting: then the swing again, from up there
        if (t_s < l.stumble_t0_s + s_.stumble_retract_s - 1e-9) break;
        l.stumble_t0_s = -1.0;
        begin_swing(leg, model, l.stumble_to, t_s, s_.stumble_swing_s);
      }
      const double s = (t_s - l.liftoff_t_s) / std::max(l.planned_end_s - l.liftoff_t_s, 1e-3);
      if (s < 0.5) l.target = swing_target(leg, model, l.planned_end_s - t_s);  // frozen after
      if (sensed && s > 0.5) {
        land(l.planned_end_s - t_s > s_.late_after_s);
      } else if (t_s >= l.planned_end_s - 1e-9) {
        l.phase = LegPhase::kLate;
      }
      break;
    }
    case LegPhase::kLate:
      if (sensed) {
        land(false);
      } else if (!l.late_counted && t_s - l.planned_end_s > s_.late_after_s) {
        l.late_counted = true;
        ++counters_.late_touchdowns;
      }
      break;
  }
  out_.phase[i] = l.phase;
  out_.in_contact[i] = l.phase == LegPhase::kStance;
  out_.contact_damping_per_s[i] = 0.0;
  out_.max_normal_force_n[i] = s_.full_load_n;
  if (l.phase == LegPhase::kStance) {
    const double span = s_.full_load_n - lambda_min_n_;
    double bound = s_.full_load_n;
    if (s_.load_s > 0.0)
      bound = std::min(bound, lambda_min_n_ + span * std::clamp((t_s - l.touchdown_t_s) / s_.load_s, 0.0, 1.0));
    if (l.unload_t0_s >= 0.0 && s_.unload_s > 0.0) {
      bound = std::min(bound, lambda_min_n_ + span * std::clamp(1.0 - (t_s - l.unload_t0_s) / s_.unload_s, 0.0, 1.0));
    }
    out_.max_normal_force_n[i] = bound;
    // Slip: the estimator sees the contact point move against the ground (not the foot
    // rolling on its passive ankle at touch-down and lift-off, which a speed threshold on the
    // ankle centre took for slips, ~50-60 per 20 s on flat ground).
    const bool likely = p_slip > s_.slip_probability && t_s - l.touchdown_t_s > s_.load_s;
    if (!likely) l.slip_since_s = -1.0;
    if (likely && l.slip_since_s < 0.0) l.slip_since_s = t_s;
    const bool slipping = likely && t_s - l.slip_since_s >= s_.slip_confirm_s - 1e-9;
    if (slipping && !l.slipping) {
      ++counters_.slips;
      l.slip_until_s = t_s + s_.slip_hold_s;
    }
    l.slipping = slipping;
    out_.contact_damping_per_s[i] =
        t_s < l.slip_until_s ? std::max(s_.contact_damping_per_s, s_.slip_damping_per_s) : s_.contact_damping_per_s;
    r.foot_pos_w[i] = l.foothold;
    r.foot_vel_w[i].setZero();
    r.foot_acc_w[i].setZero();
  } else if (l.phase == LegPhase::kSwing && l.stumble_t0_s >= 0.0) {
    const SwingSample sw = straight_move(l.stumble_from, l.stumble_to, (t_s - l.stumble_t0_s) / s_.stumble_retract_s,
                                         s_.stumble_retract_s);
    r.foot_pos_w[i] = sw.pos;
    r.foot_vel_w[i] = sw.vel;
    r.foot_acc_w[i] = sw.acc;
  } else if (l.phase == LegPhase::kSwing) {
    const double duration = std::max(l.planned_end_s - l.liftoff_t_s, 1e-3);
    SwingSettings swing = s_.swing;
    swing.apex_m = l.apex_m;
    const SwingSample sw = swing_sample(l.liftoff, l.target, (t_s - l.liftoff_t_s) / duration, duration, swing);
    r.foot_pos_w[i] = sw.pos;
    r.foot_vel_w[i] = sw.vel;
    r.foot_acc_w[i] = sw.acc;
  } else {  // late: keep going down over the planned foothold
    const double down = std::min(s_.late_speed_mps * (t_s - l.planned_end_s), s_.late_max_m);
    r.foot_pos_w[i] = l.target - Eigen::Vector3d(0.0, 0.0, down);
    r.foot_vel_w[i] = Eigen::Vector3d(0.0, 0.0, down < s_.late_max_m ? -s_.late_speed_mps : 0.0);
    r.foot_acc_w[i].setZero();
  }
  l.swing_ref = r.foot_pos_w[i];
}

Eigen::Vector3d WalkingController::swing_target(int leg, const RobotModel &model, double remaining_s) const {
  const Leg &l = legs_[static_cast<size_t>(leg)];
  Eigen::Vector3d p = plan_foothold(leg, model, remaining_s);
  if (l.stumbles == 0) return p;
  // Past the edge the toe was caught on by a foot's length at least, not on the edge itself.
  const double past = l.stumble_dir.dot((p - l.stumble_from).head<2>());
  if (past < s_.stumble_reach_m) p.head<2>() += (s_.stumble_reach_m - past) * l.stumble_dir;
  return p;
}

bool WalkingController::stumbled(const Leg &l, const Eigen::Vector3d &ankle_w, bool sensed) const {
  // A foot that senses the ground is landing, not stumbling.
  if (s_.stumble_lag_m <= 0.0 || l.stumbles >= s_.stumble_max_retries || sensed || l.stumble_t0_s >= 0.0) return false;
  // Held back along the step's direction: a foot pushed aside or sliding at lift-off is not
  // caught on anything.
  const Eigen::Vector2d step = (l.target - l.liftoff).head<2>();
  if (step.norm() < s_.stumble_lag_m) return false;
  return step.normalized().dot((l.swing_ref - ankle_w).head<2>()) > s_.stumble_lag_m;
}

void WalkingController::begin_swing(int leg, const RobotModel &model, const Eigen::Vector3d &from, double t_s,
                                    double remaining_s) {
  Leg &l = legs_[static_cast<size_t>(leg)];
  l.phase = LegPhase::kSwing;
  l.liftoff = from;
  l.liftoff_t_s = t_s;
  // A postponed step still gets a swing of at least min_swing_fraction of the nominal.
  l.planned_end_s = t_s + std::max(remaining_s, s_.min_swing_fraction * gait_.swing_duration_s());
  l.late_counted = false;
  l.target = swing_target(leg, model, l.planned_end_s - t_s);
  l.apex_m = drive_limited_apex(model.leg_jacobian(leg), leg_speed_limits(model, leg), l.liftoff, l.target,
                                l.planned_end_s - t_s, s_.swing);
  l.swing_ref = l.liftoff;
}

const WalkingOutput &WalkingController::update(const RobotModel &model, const VelocityCommand &cmd,
                                               const FootSensing &feet, double t_s) {
  const double dt = std::clamp(t_s - last_t_s_, 0.0, 0.1);
  start_gait_when_centred(model, cmd, t_s);
  last_t_s_ = t_s;
  integrate_base(model, cmd, dt);
  WbcReference &r = out_.ref;
  r.com_pos_w = Eigen::Vector3d(com_xy_.x(), com_xy_.y(), terrain_z(com_xy_) + height_m_);
  r.com_vel_w = Eigen::Vector3d(v_cmd_w_.x(), v_cmd_w_.y(), terrain_.x() * v_cmd_w_.x() + terrain_.y() * v_cmd_w_.y());
  r.com_acc_w.setZero();
  r.base_quat_wb = Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(pitch_, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(roll_, Eigen::Vector3d::UnitX());
  r.base_angvel_w = Eigen::Vector3d(0.0, 0.0, wz_cmd_);
  r.base_angacc_w.setZero();
  for (int leg = 0; leg < kNumLegs; ++leg) update_leg(leg, model, feet, t_s);
  return out_;
}

}  // namespace sf::host
