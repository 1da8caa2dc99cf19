#include "sf/host/wbc_tasks.h"

#include <algorithm>
#include <cmath>

namespace sf::host {

int count_contacts(const ContactMask &c) {
  int n = 0;
  for (bool b : c) n += b ? 1 : 0;
  return n;
}

TaskWriter::TaskWriter(HqpTask &task, int eq_rows, int ineq_rows) : t_(task) { t_.set_rows(eq_rows, ineq_rows, kNx); }
Eigen::Block<HqpMatrix> TaskWriter::eq_a(int rows) { return t_.a.block(eq_row_, 0, rows, kNx); }
Eigen::VectorBlock<HqpVector> TaskWriter::eq_b(int rows) { return t_.b.segment(eq_row_, rows); }
Eigen::Block<HqpMatrix> TaskWriter::in_d(int rows) { return t_.d.block(in_row_, 0, rows, kNx); }
Eigen::VectorBlock<HqpVector> TaskWriter::in_f(int rows) { return t_.f.segment(in_row_, rows); }
bool TaskWriter::complete() const { return eq_row_ == t_.eq_rows() && in_row_ == t_.ineq_rows(); }

void floating_base_eom(const RobotModel &m, TaskWriter &w) {
  auto a = w.eq_a(6);
  a.leftCols(kNv) = m.mass_matrix().topRows<6>();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    a.middleCols(lambda_index(leg), 3) = -m.leg(leg).jac_w.leftCols<6>().transpose();
  }
  w.eq_b(6) = -m.nonlinear_effects().head<6>();
  w.next_eq(6);
}

void contact_constraints(const RobotModel &m, const ContactMask &c, TaskWriter &w,
                         const std::array<double, kNumLegs> *damping_per_s) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    auto a = w.eq_a(3);
    if (c[static_cast<size_t>(leg)]) {
      a.leftCols(kNv) = m.leg(leg).jac_w;
      w.eq_b(3) = -m.leg(leg).drift_w;
      if (damping_per_s) w.eq_b(3) -= (*damping_per_s)[static_cast<size_t>(leg)] * m.leg(leg).ankle_vel_w;
    } else {
      a.middleCols(lambda_index(leg), 3).setIdentity();
      w.eq_b(3).setZero();
    }
    w.next_eq(3);
  }
}

void torque_limits(const RobotModel &m, double limit_nm, TaskWriter &w) {
  // tau = S (M qdd + h) - S J' lambda, S selecting the 12 joint rows (v indices 6..17).
  auto up = w.in_d(kNumJoints);
  up.leftCols(kNv) = m.mass_matrix().bottomRows<kNumJoints>();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    up.middleCols(lambda_index(leg), 3) = -m.leg(leg).jac_w.rightCols<kNumJoints>().transpose();
  }
  w.in_f(kNumJoints).setConstant(limit_nm);
  w.in_f(kNumJoints) -= m.nonlinear_effects().tail<kNumJoints>();
  w.next_in(kNumJoints);
  auto down = w.in_d(kNumJoints);
  down = -up;
  w.in_f(kNumJoints).setConstant(limit_nm);
  w.in_f(kNumJoints) += m.nonlinear_effects().tail<kNumJoints>();
  w.next_in(kNumJoints);
}

void friction_pyramid(const ContactMask &c, const std::array<SurfaceFrame, kNumLegs> &frames, double mu,
                      double lambda_min_n, TaskWriter &w) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!c[static_cast<size_t>(leg)]) continue;
    const SurfaceFrame &f = frames[static_cast<size_t>(leg)];
    auto d = w.in_d(5).middleCols(lambda_index(leg), 3);
    d.row(0) = (f.t_h - mu * f.n).transpose();   // eq. 7, +t_h
    d.row(1) = (-f.t_h - mu * f.n).transpose();  // eq. 7, -t_h
    d.row(2) = (f.t_l - mu * f.n).transpose();   // eq. 8, +t_l
    d.row(3) = (-f.t_l - mu * f.n).transpose();  // eq. 8, -t_l
    d.row(4) = -f.n.transpose();                 // eq. 9
    auto rhs = w.in_f(5);
    rhs.head<4>().setZero();
    rhs(4) = -lambda_min_n;
    w.next_in(5);
  }
}

int finite_bounds(const ContactMask &c, const std::array<double, kNumLegs> &max_normal_force_n) {
  int n = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    n += (c[i] && std::isfinite(max_normal_force_n[i])) ? 1 : 0;
  }
  return n;
}

void normal_force_bounds(const ContactMask &c, const std::array<SurfaceFrame, kNumLegs> &frames,
                         const std::array<double, kNumLegs> &max_normal_force_n, TaskWriter &w) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    if (!c[i] || !std::isfinite(max_normal_force_n[i])) continue;
    w.in_d(1).middleCols(lambda_index(leg), 3) = frames[i].n.transpose();
    w.in_f(1)(0) = max_normal_force_n[i];
    w.next_in(1);
  }
}

void joint_acceleration_bounds(const RobotModel &m, const JointLimitSettings &s, JointAccelerationBounds &out) {
  const JointLimits &l = m.joint_limits();
  const double hp = s.position_horizon_s, hv = s.velocity_horizon_s;
  for (int k = 0; k < kNumJoints; ++k) {
    const size_t i = static_cast<size_t>(k);
    const double q = m.joint_pos_rad(k), v = m.joint_vel_radps(k);
    const double up_v = (l.velocity_radps[i] - v) / hv, lo_v = (-l.velocity_radps[i] - v) / hv;
    const double up_p = (l.upper_rad[i] - q - 2.0 * hp * v) / (hp * hp);
    const double lo_p = (l.lower_rad[i] - q - 2.0 * hp * v) / (hp * hp);
    // lo_v <= lower <= upper <= up_v (lo_p < up_p, since lower_rad < upper_rad).
    out.upper[i] = std::min(up_v, std::max(up_p, lo_v));
    out.lower[i] = std::max(lo_v, std::min(lo_p, up_v));
  }
}

int joint_limit_rows(const JointAccelerationBounds &b, const JointLimitSettings &s, const ContactMask &c) {
  if (!s.enabled) return 0;
  int n = 0;
  for (int k = 0; k < kNumJoints; ++k) {
    if (c[static_cast<size_t>(k / kJointsPerLeg)]) continue;
    n += b.upper[static_cast<size_t>(k)] < s.inactive_above_radps2 ? 1 : 0;
    n += b.lower[static_cast<size_t>(k)] > -s.inactive_above_radps2 ? 1 : 0;
  }
  return n;
}

void joint_limits(const RobotModel &m, const JointAccelerationBounds &b, const JointLimitSettings &s,
                  const ContactMask &c, TaskWriter &w) {
  if (!s.enabled) return;
  for (int k = 0; k < kNumJoints; ++k) {
    const size_t i = static_cast<size_t>(k);
    if (c[i / kJointsPerLeg]) continue;
    const int iv = m.joint_v_index(k / kJointsPerLeg, k % kJointsPerLeg);
    if (b.upper[i] < s.inactive_above_radps2) {  // qdd_k <= upper
      w.in_d(1)(0, iv) = 1.0;
      w.in_f(1)(0) = b.upper[i];
      w.next_in(1);
    }
    if (b.lower[i] > -s.inactive_above_radps2) {  // -qdd_k <= -lower
      w.in_d(1)(0, iv) = -1.0;
      w.in_f(1)(0) = -b.lower[i];
      w.next_in(1);
    }
  }
}

void com_motion(const RobotModel &m, const Eigen::Vector3d &com_acc_des_w, TaskWriter &w) {
  w.eq_a(3).leftCols(kNv) = m.com_jacobian();
  w.eq_b(3) = com_acc_des_w - m.com_drift_w();
  w.next_eq(3);
}

Eigen::Vector3d attitude_error_w(const Eigen::Quaterniond &ref_wb, const RobotModel &m) {
  const Eigen::AngleAxisd err(ref_wb.toRotationMatrix() * m.r_wb().transpose());
  return err.angle() * err.axis();
}

void base_angular_motion(const RobotModel &m, const Eigen::Vector3d &angacc_des_w, TaskWriter &w) {
  // World angular acceleration of the base = R_WB * d/dt(omega_B) (omega x omega = 0).
  w.eq_a(3).middleCols(3, 3) = m.r_wb();
  w.eq_b(3) = angacc_des_w;
  w.next_eq(3);
}

void swing_leg_motion(const RobotModel &m, const ContactMask &c,
                      const std::array<Eigen::Vector3d, kNumLegs> &foot_acc_des_w, double weight, TaskWriter &w) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (c[static_cast<size_t>(leg)]) continue;
    w.eq_a(3).leftCols(kNv) = weight * m.leg(leg).jac_w;
    w.eq_b(3) = weight * (foot_acc_des_w[static_cast<size_t>(leg)] - m.leg(leg).drift_w);
    w.next_eq(3);
  }
}

void contact_force_optimization(const ContactMask &c, const std::array<SurfaceFrame, kNumLegs> &frames, double gamma,
                                TaskWriter &w) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!c[static_cast<size_t>(leg)]) continue;
    const SurfaceFrame &f = frames[static_cast<size_t>(leg)];
    auto a = w.eq_a(3).middleCols(lambda_index(leg), 3);
    a.row(0) = f.t_h.transpose();
    a.row(1) = f.t_l.transpose();
    a.row(2) = gamma * f.n.transpose();
    w.eq_b(3).setZero();
    w.next_eq(3);
  }
}

void joint_torques(const RobotModel &m, const Eigen::VectorXd &x, std::array<double, kNumJoints> &tau_nm) {
  Eigen::Matrix<double, kNumJoints, 1> tau =
      m.mass_matrix().bottomRows<kNumJoints>() * x.head<kNv>() + m.nonlinear_effects().tail<kNumJoints>();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    tau.noalias() -= m.leg(leg).jac_w.rightCols<kNumJoints>().transpose() * x.segment<3>(lambda_index(leg));
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
      tau_nm[static_cast<size_t>(leg * kJointsPerLeg + j)] = tau(m.joint_v_index(leg, j) - 6);
    }
  }
}

}  // namespace sf::host
