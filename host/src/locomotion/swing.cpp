#include "sf/host/swing.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace sf::host {
namespace {

// Cubic Hermite on u in [0, 1]: value, d/du, d2/du2 from end values and end slopes (per u).
void hermite(double u, double y0, double m0, double y1, double m1, double &y, double &dy, double &ddy) {
  const double u2 = u * u, u3 = u2 * u;
  y = (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * y1 + (u3 - u2) * m1;
  dy = (6 * u2 - 6 * u) * y0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * y1 + (3 * u2 - 2 * u) * m1;
  ddy = (12 * u - 6) * y0 + (6 * u - 4) * m0 + (-12 * u + 6) * y1 + (6 * u - 2) * m1;
}

}  // namespace

Eigen::Vector3d raibert_foothold(const Eigen::Vector3d &p_hip_w, const Eigen::Vector2d &v_cmd_w,
                                 const Eigen::Vector2d &v_meas_w, double stance_duration_s, double com_height_m,
                                 double gravity_mps2, const FootholdSettings &s) {
  Eigen::Vector2d feedback = std::sqrt(std::max(com_height_m, 0.0) / gravity_mps2) * (v_meas_w - v_cmd_w);
  if (feedback.norm() > s.feedback_max_m) feedback *= s.feedback_max_m / feedback.norm();
  Eigen::Vector2d step = 0.5 * stance_duration_s * v_cmd_w + feedback;
  if (step.norm() > s.reach_max_m) step *= s.reach_max_m / step.norm();
  return {p_hip_w.x() + step.x(), p_hip_w.y() + step.y(), p_hip_w.z()};
}

SwingSample straight_move(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, double s, double duration_s) {
  s = std::clamp(s, 0.0, 1.0);
  const double T = std::max(duration_s, 1e-3);
  const double s2 = s * s, s3 = s2 * s;
  const double m = s3 * (10.0 - 15.0 * s + 6.0 * s2);
  const double dm = 30.0 * s2 * (1.0 - 2.0 * s + s2) / T;
  const double ddm = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2) / (T * T);
  const Eigen::Vector3d d = p1 - p0;
  return {p0 + m * d, dm * d, ddm * d};
}

SwingSample swing_sample(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, double s, double duration_s,
                         const SwingSettings &st) {
  s = std::clamp(s, 0.0, 1.0);
  const double T = std::max(duration_s, 1e-3);
  // x, y: minimum jerk (z replaced below).
  SwingSample out = straight_move(p0, p1, s, T);
  // z: up to the apex over the first half, down over the second (each half lasts T / 2).
  const double apex = std::max(p0.z(), p1.z()) + st.apex_m;
  const double half = 0.5 * T;
  double z, dz, ddz;
  if (s < 0.5) {
    hermite(2.0 * s, p0.z(), st.liftoff_speed_mps * half, apex, 0.0, z, dz, ddz);
  } else {
    hermite(2.0 * s - 1.0, apex, 0.0, p1.z(), -st.touchdown_speed_mps * half, z, dz, ddz);
  }
  out.pos.z() = z;
  out.vel.z() = dz / half;
  out.acc.z() = ddz / (half * half);
  return out;
}

double drive_limited_apex(const Eigen::Matrix3d &leg_jacobian, const Eigen::Vector3d &joint_speed_limit_radps,
                          const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, double duration_s,
                          const SwingSettings &s) {
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(leg_jacobian);
  if (!lu.isInvertible() || s.apex_m <= s.min_apex_m) return std::min(s.apex_m, s.min_apex_m);
  // The largest joint speed over the swing, relative to the allowed share of each limit.
  const auto worst = [&](double apex_m) {
    SwingSettings st = s;
    st.apex_m = apex_m;
    double w = 0.0;
    constexpr int kSamples = 24;
    for (int k = 1; k < kSamples; ++k) {
      const Eigen::Vector3d qd = lu.solve(swing_sample(p0, p1, k / double(kSamples), duration_s, st).vel);
      w = std::max(w, (qd.cwiseAbs().array() / (s.joint_speed_fraction * joint_speed_limit_radps.array())).maxCoeff());
    }
    return w;
  };
  if (worst(s.apex_m) <= 1.0) return s.apex_m;
  if (worst(s.min_apex_m) > 1.0) return s.min_apex_m;
  double lo = s.min_apex_m, hi = s.apex_m;  // lo fits, hi does not: the speed grows with the apex
  for (int i = 0; i < 12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (worst(mid) <= 1.0 ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace sf::host
