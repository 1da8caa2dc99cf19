#include "sf/host/state_estimation.h"

#include <cmath>

#include "sf/host/footd.h"

namespace sf::host {
namespace {

BaseEstimatorSettings with_imu_mount(BaseEstimatorSettings f, const RobotModel &model, const std::string &frame) {
  const Eigen::Isometry3d t = model.frame_in_base(frame);
  f.r_bi = t.linear();
  f.p_bi = t.translation();
  f.gravity_mps2 = model.params().gravity_mps2;
  return f;
}

double yaw_of(const Eigen::Matrix3d &r) { return std::atan2(r(1, 0), r(0, 0)); }

}  // namespace

const char *base_source_name(BaseSource s) { return s == BaseSource::kEstimate ? "estimate" : "bus"; }

StateEstimation::StateEstimation(const EstimationSettings &s, RobotModel &model, Logger &log)
    : s_(s), model_(model), log_(log), filter_(with_imu_mount(s.filter, model, s.imu_frame)) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    sensor_contact_[static_cast<size_t>(leg)] = LegContactEstimator(ContactVariant::kFootSensor, s.contact);
    kinematic_contact_[static_cast<size_t>(leg)] = LegContactEstimator(ContactVariant::kKinematicsOnly, s.contact);
  }
  last_reject_log_s_.fill(-1e9);
  const BaseEstimatorSettings &f = filter_.settings();
  log_.log("info", "state estimation: base from %s, contacts from %s; torso IMU at %s (%.4f %.4f %.4f m in B)",
           base_source_name(s_.source), contact_variant_name(s_.variant), s_.imu_frame.c_str(), f.p_bi.x(), f.p_bi.y(),
           f.p_bi.z());
}

const LegContact &StateEstimation::contact(ContactVariant v, int leg) const {
  const size_t i = static_cast<size_t>(leg);
  return v == ContactVariant::kFootSensor ? sensor_contact_[i].output() : kinematic_contact_[i].output();
}

bool StateEstimation::base_usable() const {
  if (s_.source == BaseSource::kBus) return true;  // the bus's own age check applies
  return filter_.initialised() && !imu_lost_;
}

bool StateEstimation::base_ready() const {
  if (s_.source == BaseSource::kBus) return true;
  return base_usable() && filter_.tilt_sd_rad() < s_.ready_tilt_sd_rad;
}

bool StateEstimation::base_degraded() const {
  if (s_.source == BaseSource::kBus || !ready_once_) return false;
  return !base_usable() || filter_.tilt_sd_rad() > s_.degraded_tilt_sd_rad;
}

void StateEstimation::check_encoders(const RobotState &joints, std::array<bool, kNumLegs> &leg_ok) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    bool ok = true;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const size_t k = static_cast<size_t>(leg * kJointsPerLeg + j);
      const double q = joints.joint_pos_rad[k];
      if (!std::isfinite(q) || (have_q_ && std::fabs(q - last_q_[k]) > s_.encoder_jump_rad)) {
        if (ok) {
          ++counters_.encoder_jumps;
          log_.log("warn", "joint %s_%s: encoder jump %.3f -> %.3f rad in one tick: leg kinematics not used",
                   kLegNames[static_cast<size_t>(leg)], kJointNames[static_cast<size_t>(j)], last_q_[k], q);
        }
        ok = false;
      }
    }
    leg_ok[static_cast<size_t>(leg)] = ok;
  }
  last_q_ = joints.joint_pos_rad;
  have_q_ = true;
}

void StateEstimation::log_imu_reject(ImuReject why, double t_s) {
  double &last = last_reject_log_s_[static_cast<size_t>(why)];
  if (t_s - last < 1.0) return;  // at most once a second per reason; the counters have all
  last = t_s;
  log_.log("warn", "torso IMU: sample rejected (%s), %llu so far; the estimate runs on kinematics and older samples",
           imu_reject_name(why),
           static_cast<unsigned long long>(filter_.counters().imu_rejected[static_cast<size_t>(why)]));
}

void StateEstimation::update_contacts(const FootDriver &feet, const std::array<bool, kNumLegs> &expected,
                                      const std::array<bool, kNumLegs> &leg_ok, const RobotState &joints) {
  const BaseEstimate e = filter_.estimate();
  const Eigen::Matrix3d r_wb = e.quat_wb.toRotationMatrix();
  std::array<Eigen::Vector3d, kNumLegs> foot_vel_w;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    foot_vel_w[i] = e.linvel_w + r_wb * (e.angvel_b.cross(body_.ankle_pos_b[i]) + body_.ankle_vel_b[i]);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    const FootState &f = feet.foot(leg);
    ContactEvidence ev;
    ev.expected_valid = true;
    ev.expected_stance = expected[i];
    if (filter_.initialised() && leg_ok[i]) {
      ev.foot_valid = true;
      ev.foot_pos_w = e.pos_w + r_wb * body_.ankle_pos_b[i];
      // Contact states as they stand: this tick's for the legs already updated.
      std::array<bool, kNumLegs> stance{};
      for (size_t k = 0; k < kNumLegs; ++k) stance[k] = legs_[k].valid && legs_[k].contact;
      ev.foot_vel_w = velocity_against_ground(i, foot_vel_w, stance);
    }
    ContactEvidence sensed = ev;
    if (f.valid && f.wrench_usable()) {
      sensed.force_valid = true;
      sensed.force_normal_n = f.force_n.z();
    }
    if (f.valid && f.contact != FootContact::kUnknown) {
      sensed.flag_valid = true;
      sensed.flag_stance = f.contact == FootContact::kStance;
    }
    if (!sensed.force_valid) ++counters_.foot_evidence_dropped;
    // Kinematics/dynamics only: the normal force the joint torques imply, J_leg^T lambda =
    // h_leg - tau_leg (the model's terms of the last tick; leg accelerations neglected).
    ContactEvidence kin = ev;
    const Eigen::Matrix3d jt = model_.leg_jacobian(leg).transpose();
    Eigen::Vector3d rhs;
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int iv = model_.joint_v_index(leg, j);
      rhs(j) = model_.nonlinear_effects()(iv) - joints.joint_torque_nm[static_cast<size_t>(leg * kJointsPerLeg + j)];
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(jt);
    if (leg_ok[i] && lu.isInvertible()) {
      const Eigen::Vector3d lambda = lu.solve(rhs);
      kin.force_valid = lambda.allFinite();
      kin.force_normal_n = lambda.z();
    }
    sensor_contact_[i].update(sensed);
    kinematic_contact_[i].update(kin);
    const LegContact &c = contact(s_.variant, leg);
    LegMeasurement &m = legs_[i];
    m.ankle_pos_b = body_.ankle_pos_b[i];
    m.valid = leg_ok[i];
    m.contact = c.state != LegContactState::kSwing;
    m.slipping = c.state == LegContactState::kSlip;
  }
}

void StateEstimation::compare_with_bus(const RobotBus &bus) {
  const RobotState &b = bus.state();
  const BaseEstimate e = filter_.estimate();
  const Eigen::Matrix3d r_est = e.quat_wb.toRotationMatrix(), r_bus = b.base_quat_wb.toRotationMatrix();
  if (!aligned_) {
    // Estimate's W -> bus world: the yaw and origin the estimator cannot know.
    align_r_ = Eigen::AngleAxisd(yaw_of(r_bus) - yaw_of(r_est), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    align_p_ = b.base_pos_w - align_r_ * e.pos_w;
    aligned_ = true;
  }
  const Eigen::Matrix3d r = align_r_ * r_est;
  error_.known = true;
  error_.position_m = (align_r_ * e.pos_w + align_p_ - b.base_pos_w).norm();
  error_.yaw_rad = std::remainder(yaw_of(r) - yaw_of(r_bus), 2.0 * M_PI);
  const Eigen::Vector3d z_est = r.transpose() * Eigen::Vector3d::UnitZ(),
                        z_bus = r_bus.transpose() * Eigen::Vector3d::UnitZ();
  error_.tilt_rad = std::acos(std::clamp(z_est.dot(z_bus), -1.0, 1.0));
  error_.velocity_mps = (align_r_ * e.linvel_w - b.base_linvel_w).norm();
}

void StateEstimation::update(uint32_t tick, double t_s, RobotBus &bus, const FootDriver &feet,
                             const std::array<bool, kNumLegs> &expected_stance) {
  const RobotState &joints = bus.state();
  std::array<bool, kNumLegs> leg_ok{};
  check_encoders(joints, leg_ok);
  model_.body_kinematics(joints, body_);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    legs_[static_cast<size_t>(leg)].ankle_pos_b = body_.ankle_pos_b[static_cast<size_t>(leg)];
    legs_[static_cast<size_t>(leg)].valid = leg_ok[static_cast<size_t>(leg)];
    bool still = true;
    for (int j = 0; j < kJointsPerLeg; ++j)
      still = still && std::fabs(joints.joint_vel_radps[static_cast<size_t>(leg * kJointsPerLeg + j)]) <
                           filter_.settings().init_joint_rate_tol_radps;
    legs_[static_cast<size_t>(leg)].joints_still = still;
  }

  // Torso IMU: one new sample per tick; a missing one is bridged, a long silence is a loss.
  const bool fresh = bus.take_imu_count() > 0;
  const uint32_t age = bus.torso_imu_age_ticks(tick);
  if (fresh) {
    const TorsoImuReading &r = bus.torso_imu();
    ImuSample s;
    s.gyro_radps = r.gyro_radps;
    s.accel_mps2 = r.accel_mps2;
    s.saturated = r.saturated_gyro || r.saturated_accel;
    s.device_error = r.device_error;
    const ImuReject why = filter_.check(s);
    if (why != ImuReject::kNone) log_imu_reject(why, t_s);
    const bool was = filter_.initialised();
    filter_.propagate(s, t_s, legs_);
    if (!was && filter_.initialised())
      log_.log("info", "state estimation: initialised from %d still IMU samples (yaw 0, base at the origin)",
               filter_.settings().init_samples);
    had_imu_ = true;
  } else if (had_imu_) {
    ++counters_.imu_missing_ticks;
  }
  const bool lost = had_imu_ && age > s_.imu_max_age_ticks;
  if (lost && !imu_lost_) {
    ++counters_.imu_losses;
    log_.log("warn", "torso IMU lost: no TorsoImu for %u ticks (limit %u): base state unknown, safe mode",
             age == UINT32_MAX ? 0u : age, s_.imu_max_age_ticks);
  } else if (!lost && imu_lost_) {
    log_.log("info", "torso IMU back");
  }
  imu_lost_ = lost;

  update_contacts(feet, expected_stance, leg_ok, joints);
  filter_.correct(legs_);

  control_ = joints;
  if (s_.source == BaseSource::kEstimate) {
    const BaseEstimate e = filter_.estimate();
    control_.base_pos_w = e.pos_w;
    control_.base_quat_wb = e.quat_wb;
    control_.base_linvel_w = e.linvel_w;
    control_.base_angvel_b = e.angvel_b;
  }
  if (bus.base_state_seen() && filter_.initialised()) compare_with_bus(bus);
  ready_once_ = ready_once_ || base_ready();
}

}  // namespace sf::host
