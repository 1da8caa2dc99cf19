#include "sf/host/wbc.h"

namespace sf::host {
namespace {

// Priority 0's inequalities: torque limits, pyramid + load bound, joint limits.
constexpr int kPriority0IneqRows = 2 * kNumJoints + 6 * kNumLegs + 2 * kNumJoints;

std::vector<HqpLevelCapacity> table_ii_capacity() {
  return {
      {kEomRows + 3 * kNumLegs, kPriority0IneqRows},  // priority 0
      {6 + 3 * kNumLegs, 0},                          // priority 1
      {3 * kNumLegs, 0},                              // priority 2
  };
}

std::vector<HqpLevelCapacity> relaxed_capacity() {
  return {
      {kEomRows + 3 * kNumLegs, kPriority0IneqRows},  // 0a: dynamics, swing lambda = 0, limits
      {3 * kNumLegs, 0},                              // 0b: stance no-motion rows
      {6 + 3 * kNumLegs, 0},                          // priority 1
      {3 * kNumLegs, 0},                              // priority 2
  };
}

Eigen::Vector3d pd(const PdGains &g, const Eigen::Vector3d &pos_err, const Eigen::Vector3d &vel_err,
                   const Eigen::Vector3d &ff) {
  return ff + g.kp * pos_err + g.kd * vel_err;
}

}  // namespace

WholeBodyController::WholeBodyController(RobotModel &model, const WbcSettings &settings)
    : model_(model),
      settings_(settings),
      hqp_(kNx, table_ii_capacity(), settings.solver),
      relaxed_hqp_(settings.relax_contact_motion
                       ? std::make_unique<HierarchicalQp>(kNx, relaxed_capacity(), settings.solver)
                       : nullptr) {}

void WholeBodyController::build_tasks(const ContactInput &contacts, const WbcReference &ref, WbcOutput &out) {
  const RobotModel &m = model_;
  const ContactMask &c = contacts.in_contact;
  const int nc = count_contacts(c);

  // Normals: the plane through the contact points (standard controller) and, in the
  // terrain-aware mode, each foot's sensed normal where it has one.
  int k = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (c[static_cast<size_t>(leg)]) contact_points_.col(k++) = m.leg(leg).ankle_pos_w;
  }
  const PlaneFitResult plane = plane_fit_.fit(contact_points_.leftCols(k));
  out.plane_normal_w = plane.normal;
  out.plane_centroid_w = plane.centroid;
  out.plane_status = plane.status;
  const bool terrain_aware = settings_.mode == ControllerMode::kTerrainAware;
  out.gamma = terrain_aware ? settings_.gamma : 1.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    const bool sensed = terrain_aware && contacts.sensed_normal_valid[i];
    out.frames[i] = surface_frame(sensed ? contacts.sensed_normal_w[i] : plane.normal, m.r_wb());
  }

  {  // priority 0
    const int bounds = finite_bounds(c, contacts.max_normal_force_n);
    joint_acceleration_bounds(m, settings_.joint_limits, joint_bounds_);
    const int limit_rows = joint_limit_rows(joint_bounds_, settings_.joint_limits, c);
    TaskWriter w(hqp_.task(0), kEomRows + 3 * kNumLegs, 2 * kNumJoints + 5 * nc + bounds + limit_rows);
    floating_base_eom(m, w);
    contact_constraints(m, c, w, &contacts.contact_damping_per_s);
    torque_limits(m, settings_.torque_limit_nm, w);
    friction_pyramid(c, out.frames, settings_.mu, settings_.lambda_min_n, w);
    normal_force_bounds(c, out.frames, contacts.max_normal_force_n, w);
    joint_limits(m, joint_bounds_, settings_.joint_limits, c, w);
  }
  {  // priority 1
    TaskWriter w(hqp_.task(1), 6 + 3 * (kNumLegs - nc), 0);
    com_motion(m, pd(settings_.com, ref.com_pos_w - m.com_w(), ref.com_vel_w - m.com_vel_w(), ref.com_acc_w), w);
    base_angular_motion(m,
                        pd(settings_.base_angular, attitude_error_w(ref.base_quat_wb, m),
                           ref.base_angvel_w - m.base_angvel_w(), ref.base_angacc_w),
                        w);
    std::array<Eigen::Vector3d, kNumLegs> foot_acc;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const size_t i = static_cast<size_t>(leg);
      foot_acc[i] = pd(settings_.swing, ref.foot_pos_w[i] - m.leg(leg).ankle_pos_w,
                       ref.foot_vel_w[i] - m.leg(leg).ankle_vel_w, ref.foot_acc_w[i]);
    }
    swing_leg_motion(m, c, foot_acc, settings_.swing_weight, w);
  }
  {  // priority 2
    TaskWriter w(hqp_.task(2), 3 * nc, 0);
    contact_force_optimization(c, out.frames, out.gamma, w);
  }
}

bool WholeBodyController::update(const VectorQ &q, const VectorV &v, const ContactInput &contacts,
                                 const WbcReference &ref, WbcOutput &out) {
  update_model(q, v);
  return solve(contacts, ref, out);
}

bool WholeBodyController::solve(const ContactInput &contacts, const WbcReference &ref, WbcOutput &out) {
  build_tasks(contacts, ref, out);
  out.ok = hqp_.solve();
  out.contact_motion_relaxed = false;
  out.contact_motion_residual_sq = 0.0;
  // Only priority 0's own trouble (slack, or a numerical failure there) calls for the relaxed
  // hierarchy; a failure below it is the strict HQP's to report.
  const HqpLevelReport &p0 = hqp_.report(0);
  const bool priority0_exact = p0.ok && p0.phase == HqpPhase::kExact;
  if (!priority0_exact && relaxed_hqp_ && solve_relaxed(contacts.in_contact, out)) {
    out.ok = true;
    out.x = relaxed_hqp_->x();
  } else if (out.ok) {
    out.x = hqp_.x();
  }
  if (out.ok) joint_torques(model_, out.x, out.torque_nm);
  return out.ok;
}

bool WholeBodyController::solve_relaxed(const ContactMask &c, WbcOutput &out) {
  HierarchicalQp &relaxed = *relaxed_hqp_;
  if (!split_contact_rows(hqp_.task(0), c, relaxed.task(0), relaxed.task(1))) return false;
  relaxed.task(2) = hqp_.task(1);
  relaxed.task(3) = hqp_.task(2);
  // Used only where dynamics and limits hold exactly; else (swing joint limits against torque
  // limits, say) the strict solution stands.
  if (!relaxed.solve() || relaxed.report(0).phase != HqpPhase::kExact) return false;
  out.contact_motion_relaxed = true;
  out.contact_motion_residual_sq = relaxed.report(1).eq_residual_sq;
  return true;
}

}  // namespace sf::host
