// ANYmal C rigid-body model (Pinocchio, behind this header so only one translation unit pays
// for its templates). Free-flyer: nq = 19, nv = 18. The contact point of each leg is the
// ankle's centre of rotation (paper Sec. II-C): the URDF <LEG>_FOOT frame moved by
// RobotParams::ankle_center_in_foot_frame_m; the sensorized foot's mass is lumped there,
// rigidly on the shank (the passive ankle's motion is neglected by the controller).
//
// Generalised coordinates follow Pinocchio: q = [p_WB, quat_WB (x,y,z,w), joints],
// v = [linear velocity in B, angular velocity in B, joint rates]. Joints are in Pinocchio's
// order (LF, LH, RF, RH); use joint_v_index() instead of assuming any order.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>

#include "sf/host/robot_params.h"

namespace sf::host {

constexpr int kNq = 19;
constexpr int kNv = 18;

using VectorQ = Eigen::Matrix<double, kNq, 1>;
using VectorV = Eigen::Matrix<double, kNv, 1>;
using MatrixV = Eigen::Matrix<double, kNv, kNv>;
using Jacobian3 = Eigen::Matrix<double, 3, kNv>;

// Robot state in the units of the robot bus (protocol/README.md), legs in canonical order.
struct RobotState {
  Eigen::Vector3d base_pos_w = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_quat_wb = Eigen::Quaterniond::Identity();  // q_BW: B -> W
  Eigen::Vector3d base_linvel_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angvel_b = Eigen::Vector3d::Zero();
  std::array<double, kNumJoints> joint_pos_rad{};  // [leg * 3 + joint], canonical order
  std::array<double, kNumJoints> joint_vel_radps{};
  std::array<double, kNumJoints> joint_torque_nm{};  // measured by the drives
};

// The joints' ranges and the drives' limits, from the URDF (<limit lower upper velocity
// effort>), canonical order [leg * 3 + joint].
struct JointLimits {
  std::array<double, kNumJoints> lower_rad{}, upper_rad{}, velocity_radps{}, effort_nm{};
};

struct LegKinematics {
  Eigen::Vector3d ankle_pos_w;  // contact point
  Eigen::Vector3d ankle_vel_w;
  Jacobian3 jac_w;          // d(ankle_vel_w)/dv
  Eigen::Vector3d drift_w;  // ankle acceleration at qdd = 0 (J̇ v, classical)
  Eigen::Matrix3d r_ws;     // shank orientation (URDF <LEG>_FOOT axes) S -> W
};

// Leg kinematics in the base frame B from the joints alone (base at the origin, at rest):
// what the state and contact estimators use, independent of any base state.
struct BodyLegKinematics {
  std::array<Eigen::Vector3d, kNumLegs> ankle_pos_b{};  // contact point (ankle centre) in B
  std::array<Eigen::Vector3d, kNumLegs> ankle_vel_b{};  // its velocity in B from the joint rates
};

class RobotModel {
 public:
  explicit RobotModel(const RobotParams &params);  // throws ConfigError on a bad URDF
  ~RobotModel();
  RobotModel(const RobotModel &) = delete;
  RobotModel &operator=(const RobotModel &) = delete;

  const RobotParams &params() const { return params_; }
  const JointLimits &joint_limits() const { return limits_; }
  double total_mass_kg() const { return total_mass_kg_; }
  // v index of joint `joint` (0 HAA, 1 HFE, 2 KFE) of canonical leg `leg`; q index is +1.
  int joint_v_index(int leg, int joint) const { return joint_v_index_[leg][joint]; }

  void state_to_qv(const RobotState &s, VectorQ &q, VectorV &v) const;

  // Forward kinematics of the legs in B (own Pinocchio data: the terms below stay). No heap.
  void body_kinematics(const RobotState &s, BodyLegKinematics &out);
  // Placement of a URDF frame (e.g. imu_link) in B; throws ConfigError when there is none.
  Eigen::Isometry3d frame_in_base(const std::string &name) const;

  // Computes every term below for (q, v). No heap allocation.
  void update(const VectorQ &q, const VectorV &v);

  const MatrixV &mass_matrix() const { return mass_; }
  const VectorV &nonlinear_effects() const { return nle_; }  // C(q,v) v + g(q)
  const LegKinematics &leg(int i) const { return legs_[static_cast<size_t>(i)]; }
  // The ankle's velocity in W over the leg's own joint velocities (HAA, HFE, KFE): the leg's
  // columns of leg(i).jac_w.
  Eigen::Matrix3d leg_jacobian(int i) const;
  const Eigen::Vector3d &com_w() const { return com_; }
  const Eigen::Vector3d &com_vel_w() const { return com_vel_; }
  const Jacobian3 &com_jacobian() const { return jac_com_; }
  const Eigen::Vector3d &com_drift_w() const { return com_drift_; }
  const Eigen::Matrix3d &r_wb() const { return r_wb_; }
  const Eigen::Vector3d &base_angvel_w() const { return base_angvel_w_; }
  // Joint position and rate at the last update(), canonical order [leg * 3 + joint].
  double joint_pos_rad(int k) const { return q_(joint_v_index_[k / kJointsPerLeg][k % kJointsPerLeg] + 1); }
  double joint_vel_radps(int k) const { return v_(joint_v_index_[k / kJointsPerLeg][k % kJointsPerLeg]); }

  // Inverse dynamics by RNEA (an algorithm independent of the CRBA + NLE path above):
  // tau = M(q) a + C(q,v) v + g(q) (rows 0..5: the generalised force on the floating base).
  VectorV rnea(const VectorQ &q, const VectorV &v, const VectorV &a);

  // A standing configuration: the joint angles given per leg (HAA, HFE, KFE; front legs,
  // hind legs mirror HFE/KFE), the base at height_m above the lowest ankle.
  VectorQ standing_configuration(double hfe_rad, double kfe_rad) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RobotParams params_;
  double total_mass_kg_ = 0.0;
  std::array<std::array<int, kJointsPerLeg>, kNumLegs> joint_v_index_{};
  JointLimits limits_;
  VectorQ q_ = VectorQ::Zero();
  VectorV v_ = VectorV::Zero();
  MatrixV mass_;
  VectorV nle_;
  std::array<LegKinematics, kNumLegs> legs_;
  Eigen::Vector3d com_, com_vel_, com_drift_, base_angvel_w_;
  Jacobian3 jac_com_;
  Eigen::Matrix3d r_wb_;
};

}  // namespace sf::host
