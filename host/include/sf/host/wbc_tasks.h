// The tasks of Table II as rows of the hierarchical QP. Decision vector (kNx = 30):
//     x = [ qdd (18) ; lambda_LF ; lambda_RF ; lambda_LH ; lambda_RH ]   (forces in W, N)
// Every leg owns a lambda block so the problem's size never changes (no reallocation when
// the contact set does); a leg in swing gets lambda_i = 0 as a priority-0 equality, which
// removes exactly the variables the paper does not create for it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "sf/host/drift_correction.h"
#include "sf/host/hqp.h"
#include "sf/host/robot_model.h"

namespace sf::host {

constexpr int kNx = kNv + 3 * kNumLegs;
constexpr int lambda_index(int leg) { return kNv + 3 * leg; }

using ContactMask = std::array<bool, kNumLegs>;
int count_contacts(const ContactMask &c);

// Row-by-row writer into one HqpTask, sized up front from the row counts.
class TaskWriter {
 public:
  TaskWriter(HqpTask &task, int eq_rows, int ineq_rows);
  // Returns the block of `rows` equality rows (A) and their right-hand side (b).
  Eigen::Block<HqpMatrix> eq_a(int rows);
  Eigen::VectorBlock<HqpVector> eq_b(int rows);
  void next_eq(int rows) { eq_row_ += rows; }
  Eigen::Block<HqpMatrix> in_d(int rows);
  Eigen::VectorBlock<HqpVector> in_f(int rows);
  void next_in(int rows) { in_row_ += rows; }
  bool complete() const;  // every announced row written

 private:
  HqpTask &t_;
  int eq_row_ = 0, in_row_ = 0;
};

// Priority 0 -------------------------------------------------------------------------------
// Floating-base rows of M qdd + h = S' tau + sum J_i' lambda_i (6 equality rows).
void floating_base_eom(const RobotModel &m, TaskWriter &w);
// J_i qdd + J̇_i v = -d_i J_i v for a contact (d_i: contact damping, 0 = no contact motion;
// a slipping foot gets d_i > 0, which brakes its sliding); lambda_i = 0 for a swing leg
// (3 rows per leg).
void contact_constraints(const RobotModel &m, const ContactMask &c, TaskWriter &w,
                         const std::array<double, kNumLegs> *damping_per_s = nullptr);
// |M_j qdd + h_j - J_j' lambda| <= limit on the 12 joints (24 inequality rows).
void torque_limits(const RobotModel &m, double limit_nm, TaskWriter &w);
// Friction pyramid eq. 7-9 on every contact (5 inequality rows each).
void friction_pyramid(const ContactMask &c, const std::array<SurfaceFrame, kNumLegs> &frames, double mu,
                      double lambda_min_n, TaskWriter &w);
// n_i' lambda_i <= bound_i on every contact with a finite bound (1 inequality row each): a
// foot about to lift is unloaded, one touching down loaded, gradually (walking).
int finite_bounds(const ContactMask &c, const std::array<double, kNumLegs> &max_normal_force_n);
void normal_force_bounds(const ContactMask &c, const std::array<SurfaceFrame, kNumLegs> &frames,
                         const std::array<double, kNumLegs> &max_normal_force_n, TaskWriter &w);
// Joint ranges and the drives' velocity limits as bounds on the joint accelerations:
//   position: qdd <= (upper - q - 2 h v) / h^2 (and the mirror for lower), h =
//             position_horizon_s: a critically damped approach (kp = 1/h^2, kd = 2/h), so a
//             joint driven into its range stops at the limit without overshoot;
//   velocity: v + qdd h_v within [-vmax, vmax], h_v = velocity_horizon_s.
// Where the two disagree (a joint far past its range) the velocity bound wins: the drive
// cannot move it faster than that.
struct JointLimitSettings {
  bool enabled = true;
  double position_horizon_s = 0.1;
  double velocity_horizon_s = 0.01;
  // A bound looser than this is left out (no row): far from every limit the torque limits
  // bound the accelerations long before it, and the QP stays as small as it was.
  double inactive_above_radps2 = 500.0;
};
struct JointAccelerationBounds {
  std::array<double, kNumJoints> lower{}, upper{};  // rad/s^2, canonical order
};
void joint_acceleration_bounds(const RobotModel &m, const JointLimitSettings &s, JointAccelerationBounds &out);
// Rows for the legs not in contact only: a stance leg's joints move with the base and the
// ground, so bounding their accelerations at priority 0 means braking the body within
// velocity_horizon_s. Measured on the V planks: a stance knee slid to 11 rad/s, its row asked
// for -350 rad/s^2 and the solution's contact forces collapsed from the robot's weight to
// 50 N in one tick, then jumped to twice the weight.
int joint_limit_rows(const JointAccelerationBounds &b, const JointLimitSettings &s, const ContactMask &c);
void joint_limits(const RobotModel &m, const JointAccelerationBounds &b, const JointLimitSettings &s,
                  const ContactMask &c, TaskWriter &w);
// Priority 1 -------------------------------------------------------------------------------
void com_motion(const RobotModel &m, const Eigen::Vector3d &com_acc_des_w, TaskWriter &w);
void base_angular_motion(const RobotModel &m, const Eigen::Vector3d &angacc_des_w, TaskWriter &w);
// The base's attitude error in W as a rotation vector: the turn from the measured to the
// reference orientation (the base angular task's position error).
Eigen::Vector3d attitude_error_w(const Eigen::Quaterniond &ref_wb, const RobotModel &m);
// Rows scaled by weight: where the level cannot meet every task (a swing foot held by an
// obstacle, a swing the drives' speed cannot follow), its least squares gives way on the
// swing feet before the base.
void swing_leg_motion(const RobotModel &m, const ContactMask &c,
                      const std::array<Eigen::Vector3d, kNumLegs> &foot_acc_des_w, double weight, TaskWriter &w);
// Priority 2 -------------------------------------------------------------------------------
// Eq. 10-11: [T_i' ; gamma n_i'] lambda_i = 0 per contact (3 rows each).
void contact_force_optimization(const ContactMask &c, const std::array<SurfaceFrame, kNumLegs> &frames, double gamma,
                                TaskWriter &w);

// Joint torques of a solution: tau = M_j qdd + h_j - J_j' lambda, canonical leg order.
void joint_torques(const RobotModel &m, const Eigen::VectorXd &x, std::array<double, kNumJoints> &tau_nm);

}  // namespace sf::host
