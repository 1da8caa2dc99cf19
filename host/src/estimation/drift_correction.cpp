#include "sf/host/drift_correction.h"

#include <algorithm>
#include <cmath>

namespace sf::host {
namespace {

Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

double wrap_pi(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

bool solve_ankle_constraint(const Eigen::Matrix3d &r_ws, const Eigen::Matrix3d &r_w1f, const AnkleLimits &limits,
                            AnkleSolution out[2], double singular_tol) {
  // s_y · Rz(yaw) f_x = cos(yaw)(sx fx + sy fy) + sin(yaw)(sy fx - sx fy) + sz fz = 0
  const Eigen::Vector3d s = r_ws.col(1);   // shank y axis in W
  const Eigen::Vector3d f = r_w1f.col(0);  // foot x axis in W'
  const double p = s.x() * f.x() + s.y() * f.y();
  const double q = s.y() * f.x() - s.x() * f.y();
  const double r = s.z() * f.z();
  const double amp = std::hypot(p, q);
  if (amp < singular_tol) return false;
  const double base = std::atan2(q, p);
  // Clamp: with noisy inputs the constraint can be slightly unsatisfiable; the nearest yaw
  // (the tangency point) is then the best estimate and both solutions coincide.
  const double c = std::clamp(-r / amp, -1.0, 1.0);
  const double delta = std::acos(c);
  const double yaws[2] = {wrap_pi(base + delta), wrap_pi(base - delta)};
  for (int i = 0; i < 2; ++i) {
    // M = Ry(pitch) Rx(roll) = [[cp, sp sr, sp cr], [0, cr, -sr], [-sp, cp sr, cp cr]]
    const Eigen::Matrix3d m = r_ws.transpose() * rot_z(yaws[i]) * r_w1f;
    AnkleSolution &sol = out[i];
    sol.yaw_rad = yaws[i];
    sol.pitch_rad = std::atan2(-m(2, 0), m(0, 0));
    sol.roll_rad = std::atan2(-m(1, 2), m(1, 1));
    sol.within_limits =
        std::abs(sol.pitch_rad) <= limits.pitch_max_rad && std::abs(sol.roll_rad) <= limits.roll_max_rad;
  }
  return true;
}

DriftResult DriftCorrector::update(const Eigen::Quaterniond &q_ws, const Eigen::Quaterniond &q_w1f) {
  DriftResult res;
  const Eigen::Matrix3d r_w1f = q_w1f.normalized().toRotationMatrix();
  if (!solve_ankle_constraint(q_ws.normalized().toRotationMatrix(), r_w1f, limits_, res.solutions)) {
    res.status = DriftStatus::kSingular;
  } else {
    const bool a = res.solutions[0].within_limits;
    const bool b = res.solutions[1].within_limits;
    if (a && b) {
      res.status = DriftStatus::kAmbiguous;
    } else if (!a && !b) {
      res.status = DriftStatus::kNoneWithinLimits;
    } else {
      res.status = DriftStatus::kCorrected;
      yaw_drift_rad_ = res.solutions[a ? 0 : 1].yaw_rad;
    }
  }
  res.yaw_drift_rad = yaw_drift_rad_;
  res.q_wf = Eigen::Quaterniond(rot_z(yaw_drift_rad_) * r_w1f);
  return res;
}

SurfaceFrame surface_frame(const Eigen::Vector3d &normal, const Eigen::Matrix3d &r_wb) {
  SurfaceFrame sf;
  sf.n = normal.normalized();
  Eigen::Vector3d heading = r_wb.col(0);
  Eigen::Vector3d t = heading - heading.dot(sf.n) * sf.n;
  if (t.norm() < 1e-6) {
    // Torso x axis along the normal (never in practice): fall back to the torso's y axis so
    // the basis stays orthonormal and deterministic.
    const Eigen::Vector3d side = r_wb.col(1);
    t = side - side.dot(sf.n) * sf.n;
  }
  sf.t_h = t.normalized();
  sf.t_l = sf.n.cross(sf.t_h);
  return sf;
}

}  // namespace sf::host
