#include "sf/host/standing.h"

#include <algorithm>
#include <cmath>

namespace sf::host {
namespace {

// Minimum-jerk profile s(tau) on [0, 1] and its first two derivatives in tau.
void min_jerk(double tau, double &s, double &ds, double &dds) {
  tau = std::clamp(tau, 0.0, 1.0);
  const double t2 = tau * tau, t3 = t2 * tau;
  s = t3 * (10.0 - 15.0 * tau + 6.0 * t2);
  ds = 30.0 * t2 * (1.0 - 2.0 * tau + t2);
  dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2);
}

}  // namespace

StandingController::StandingController(const StandingSettings &s) : s_(s) {}

StandingController::Pose StandingController::target_of(const BasePoseCommand &c) const {
  Pose p;
  p.com = foothold_centre_ + Eigen::Vector3d(c.com_offset_xy_m.x(), c.com_offset_xy_m.y(), c.height_m);
  p.quat = Eigen::AngleAxisd(start_yaw_ + c.yaw_offset_rad, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(c.pitch_rad, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(c.roll_rad, Eigen::Vector3d::UnitX());
  return p;
}

void StandingController::start(const RobotModel &model, double t_s) {
  foothold_centre_.setZero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    footholds_[static_cast<size_t>(leg)] = model.leg(leg).ankle_pos_w;
    foothold_centre_ += model.leg(leg).ankle_pos_w / kNumLegs;
  }
  const Eigen::Vector3d heading = model.r_wb().col(0);
  start_yaw_ = std::atan2(heading.y(), heading.x());
  from_ = {model.com_w(), Eigen::Quaterniond(model.r_wb())};
  // The first command holds the start pose (CoM over the same point, same roll and pitch)
  // at the commanded height: moving the body while the footholds stay put turns the shanks,
  // and the passive ankles have only +-25 deg pitch to follow.
  BasePoseCommand c;
  c.height_m = s_.height_m;
  c.com_offset_xy_m = (model.com_w() - foothold_centre_).head<2>();
  const Eigen::Matrix3d no_yaw =
      Eigen::AngleAxisd(-start_yaw_, Eigen::Vector3d::UnitZ()).toRotationMatrix() * model.r_wb();
  c.pitch_rad = std::asin(std::clamp(-no_yaw(2, 0), -1.0, 1.0));
  c.roll_rad = std::atan2(no_yaw(2, 1), no_yaw(2, 2));
  to_ = target_of(c);
  t0_ = t_s;
  started_ = true;
}

void StandingController::command(const BasePoseCommand &pose, double t_s) {
  from_ = {reference(t_s).com_pos_w, reference(t_s).base_quat_wb};
  to_ = target_of(pose);
  t0_ = t_s;
}

WbcReference StandingController::reference(double t_s) const {
  WbcReference r;
  const double duration = std::max(s_.stand_up_duration_s, 1e-3);
  double s, ds, dds;
  min_jerk((t_s - t0_) / duration, s, ds, dds);
  const Eigen::Vector3d delta = to_.com - from_.com;
  r.com_pos_w = from_.com + s * delta;
  r.com_vel_w = (ds / duration) * delta;
  r.com_acc_w = (dds / (duration * duration)) * delta;
  const Eigen::AngleAxisd turn(to_.quat * from_.quat.conjugate());  // world-frame rotation
  r.base_quat_wb = from_.quat.slerp(s, to_.quat);
  r.base_angvel_w = (ds / duration) * turn.angle() * turn.axis();
  r.base_angacc_w = (dds / (duration * duration)) * turn.angle() * turn.axis();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    r.foot_pos_w[static_cast<size_t>(leg)] = footholds_[static_cast<size_t>(leg)];
    r.foot_vel_w[static_cast<size_t>(leg)].setZero();
    r.foot_acc_w[static_cast<size_t>(leg)].setZero();
  }
  return r;
}

WbcReference StandingController::reference(double t_s, const RobotModel &model, const ContactMask &in_contact) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    if (in_contact[i] && !last_contact_[i]) footholds_[i] = model.leg(leg).ankle_pos_w;  // landed
    last_contact_[i] = in_contact[i];
  }
  WbcReference r = reference(t_s);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    if (in_contact[i]) continue;
    const Eigen::Vector3d p = model.leg(leg).ankle_pos_w;
    r.foot_pos_w[i] = Eigen::Vector3d(footholds_[i].x(), footholds_[i].y(), p.z() - kTouchdownLead_m);
    r.foot_vel_w[i] = Eigen::Vector3d(0.0, 0.0, -kTouchdownSpeed_mps);
    r.foot_acc_w[i].setZero();
  }
  return r;
}

}  // namespace sf::host
