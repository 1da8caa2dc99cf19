// The one translation unit that includes Pinocchio (compiles in about a minute).
#include "sf/host/robot_model.h"

#include "pinocchio_robot.h"

#include "pinocchio/algorithm/center-of-mass.hpp"
#include "pinocchio/algorithm/crba.hpp"
#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/jacobian.hpp"
#include "pinocchio/algorithm/joint-configuration.hpp"
#include "pinocchio/algorithm/kinematics.hpp"
#include "pinocchio/algorithm/rnea.hpp"
#include "pinocchio/multibody.hpp"
#include "pinocchio/parsers/urdf.hpp"

namespace sf::host {

struct RobotModel::Impl {
  pinocchio::Model model;
  std::unique_ptr<pinocchio::Data> data, body_data;
  VectorQ body_q;
  VectorV body_v;
  std::array<pinocchio::FrameIndex, kNumLegs> ankle_frame{}, shank_frame{};
  pinocchio::Data::Matrix6x frame_jac;
  VectorV zero_v = VectorV::Zero();
};

std::string ankle_frame_name(int leg) { return std::string(kLegNames[static_cast<size_t>(leg)]) + "_ANKLE"; }

pinocchio::Model build_pinocchio_robot(const RobotParams &params) {
  pinocchio::Model m;
  try {
    pinocchio::urdf::buildModel(params.urdf_path, pinocchio::JointModelFreeFlyer(), m);
  } catch (const std::exception &e) {
    throw ConfigError("robot model: cannot load URDF '" + params.urdf_path + "': " + e.what());
  }
  if (m.nq != kNq || m.nv != kNv) {
    throw ConfigError("robot model: URDF '" + params.urdf_path + "' has nq=" + std::to_string(m.nq) +
                      " nv=" + std::to_string(m.nv) + ", expected 19/18");
  }
  m.gravity.linear(Eigen::Vector3d(0.0, 0.0, -params.gravity_mps2));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string foot = std::string(kLegNames[leg]) + "_" + params.foot_frame;
    if (!m.existFrame(foot)) throw ConfigError("robot model: URDF lacks frame " + foot);
    const pinocchio::FrameIndex fid = m.getFrameId(foot);
    const pinocchio::Frame &ff = m.frames[fid];
    const pinocchio::SE3 ankle_in_joint =
        ff.placement * pinocchio::SE3(Eigen::Matrix3d::Identity(), params.ankle_center_in_foot_frame_m);
    // The foot module as a point-like body at the ankle centre (small isotropic inertia of a
    // 0.1 m sole so the mass matrix stays well conditioned).
    const double r = 0.05;
    const pinocchio::Inertia foot_inertia(params.foot_mass_kg, Eigen::Vector3d::Zero(),
                                          Eigen::Matrix3d::Identity() * 0.4 * params.foot_mass_kg * r * r);
    const pinocchio::JointIndex parent = ff.parentJoint;
    m.appendBodyToJoint(parent, foot_inertia, ankle_in_joint);
    m.addFrame(pinocchio::Frame(ankle_frame_name(leg), parent, fid, ankle_in_joint, pinocchio::OP_FRAME));
  }
  return m;
}

RobotModel::RobotModel(const RobotParams &params) : impl_(std::make_unique<Impl>()), params_(params) {
  pinocchio::Model &m = impl_->model;
  m = build_pinocchio_robot(params);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const std::string name = std::string(kLegNames[leg]) + "_" + kJointNames[j];
      if (!m.existJointName(name)) throw ConfigError("robot model: URDF lacks joint " + name);
      const auto &joint = m.joints[m.getJointId(name)];
      joint_v_index_[leg][j] = joint.idx_v();
      const size_t k = static_cast<size_t>(leg * kJointsPerLeg + j);
      limits_.lower_rad[k] = m.lowerPositionLimit(joint.idx_q());
      limits_.upper_rad[k] = m.upperPositionLimit(joint.idx_q());
      limits_.velocity_radps[k] = m.upperVelocityLimit(joint.idx_v());
      limits_.effort_nm[k] = m.upperEffortLimit(joint.idx_v());
      if (!(limits_.lower_rad[k] < limits_.upper_rad[k]) || !(limits_.velocity_radps[k] > 0.0) ||
          !(limits_.effort_nm[k] > 0.0)) {
        throw ConfigError("robot model: URDF joint " + name +
                          " has no usable <limit> (lower < upper, velocity > 0, effort > 0)");
      }
    }
    impl_->shank_frame[static_cast<size_t>(leg)] = m.getFrameId(std::string(kLegNames[leg]) + "_" + params.foot_frame);
    impl_->ankle_frame[static_cast<size_t>(leg)] = m.getFrameId(ankle_frame_name(leg));
  }
  impl_->data = std::make_unique<pinocchio::Data>(m);
  impl_->body_data = std::make_unique<pinocchio::Data>(m);
  impl_->body_q = pinocchio::neutral(m);
  impl_->body_v.setZero();
  impl_->frame_jac = pinocchio::Data::Matrix6x::Zero(6, kNv);
  total_mass_kg_ = pinocchio::computeTotalMass(m);
  update(standing_configuration(0.6, -1.2), VectorV::Zero());
}

RobotModel::~RobotModel() = default;

void RobotModel::state_to_qv(const RobotState &s, VectorQ &q, VectorV &v) const {
  const Eigen::Quaterniond quat = s.base_quat_wb.normalized();
  q.head<3>() = s.base_pos_w;
  q.segment<4>(3) = quat.coeffs();  // Eigen and Pinocchio both store x, y, z, w
  v.head<3>() = quat.conjugate() * s.base_linvel_w;
  v.segment<3>(3) = s.base_angvel_b;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int iv = joint_v_index_[leg][j];
      q(iv + 1) = s.joint_pos_rad[static_cast<size_t>(leg * kJointsPerLeg + j)];
      v(iv) = s.joint_vel_radps[static_cast<size_t>(leg * kJointsPerLeg + j)];
    }
  }
}

void RobotModel::body_kinematics(const RobotState &s, BodyLegKinematics &out) {
  RobotState joints_only = s;
  joints_only.base_pos_w.setZero();
  joints_only.base_quat_wb.setIdentity();
  joints_only.base_linvel_w.setZero();
  joints_only.base_angvel_b.setZero();
  state_to_qv(joints_only, impl_->body_q, impl_->body_v);
  const pinocchio::Model &m = impl_->model;
  pinocchio::Data &d = *impl_->body_data;
  pinocchio::forwardKinematics(m, d, impl_->body_q, impl_->body_v);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const size_t i = static_cast<size_t>(leg);
    const pinocchio::FrameIndex fid = impl_->ankle_frame[i];
    out.ankle_pos_b[i] = pinocchio::updateFramePlacement(m, d, fid).translation();
    out.ankle_vel_b[i] = pinocchio::getFrameVelocity(m, d, fid, pinocchio::LOCAL_WORLD_ALIGNED).linear();
  }
}

Eigen::Isometry3d RobotModel::frame_in_base(const std::string &name) const {
  const pinocchio::Model &m = impl_->model;
  if (!m.existFrame(name)) throw ConfigError("robot model: URDF lacks frame " + name);
  pinocchio::Data d(m);
  pinocchio::framesForwardKinematics(m, d, pinocchio::neutral(m));
  const pinocchio::SE3 &x = d.oMf[m.getFrameId(name)];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = x.rotation();
  t.translation() = x.translation();
  return t;
}

void RobotModel::update(const VectorQ &q, const VectorV &v) {
  const pinocchio::Model &m = impl_->model;
  pinocchio::Data &d = *impl_->data;
  q_ = q;
  v_ = v;
  // Mass matrix and C v + g first: their passes overwrite the kinematic quantities, which
  // the second-order pass below then recomputes for the frames.
  pinocchio::crba(m, d, q, pinocchio::Convention::WORLD);
  d.M.triangularView<Eigen::StrictlyLower>() = d.M.transpose().triangularView<Eigen::StrictlyLower>();
  mass_ = d.M;
  nle_ = pinocchio::nonLinearEffects(m, d, q, v);
  // Second-order kinematics with a = 0 gives the J̇ v drift terms of every frame and the CoM.
  pinocchio::forwardKinematics(m, d, q, v, impl_->zero_v);
  pinocchio::computeJointJacobians(m, d);
  pinocchio::centerOfMass(m, d, pinocchio::ACCELERATION, false);
  com_ = d.com[0];
  com_vel_ = d.vcom[0];
  com_drift_ = d.acom[0];
  jac_com_ = pinocchio::jacobianCenterOfMass(m, d, false);
  r_wb_ = d.oMi[1].rotation();
  base_angvel_w_ = r_wb_ * v.segment<3>(3);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    LegKinematics &lk = legs_[static_cast<size_t>(leg)];
    const pinocchio::FrameIndex fid = impl_->ankle_frame[static_cast<size_t>(leg)];
    // Only the frames read here are placed (the URDF's other frames would be most of
    // updateFramePlacements' work).
    pinocchio::updateFramePlacement(m, d, fid);
    pinocchio::updateFramePlacement(m, d, impl_->shank_frame[static_cast<size_t>(leg)]);
    impl_->frame_jac.setZero();
    pinocchio::getFrameJacobian(m, d, fid, pinocchio::LOCAL_WORLD_ALIGNED, impl_->frame_jac);
    lk.jac_w = impl_->frame_jac.topRows<3>();
    lk.ankle_pos_w = d.oMf[fid].translation();
    lk.ankle_vel_w = pinocchio::getFrameVelocity(m, d, fid, pinocchio::LOCAL_WORLD_ALIGNED).linear();
    lk.drift_w = pinocchio::getFrameClassicalAcceleration(m, d, fid, pinocchio::LOCAL_WORLD_ALIGNED).linear();
    lk.r_ws = d.oMf[impl_->shank_frame[static_cast<size_t>(leg)]].rotation();
  }
}

Eigen::Matrix3d RobotModel::leg_jacobian(int i) const {
  Eigen::Matrix3d j;
  for (int k = 0; k < kJointsPerLeg; ++k) j.col(k) = leg(i).jac_w.col(joint_v_index(i, k));
  return j;
}

VectorV RobotModel::rnea(const VectorQ &q, const VectorV &v, const VectorV &a) {
  return pinocchio::rnea(impl_->model, *impl_->data, q, v, a);
}

VectorQ RobotModel::standing_configuration(double hfe_rad, double kfe_rad) const {
  VectorQ q = pinocchio::neutral(impl_->model);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const bool front = leg < 2;  // LF, RF
    const int iv = joint_v_index_[leg][0];
    q(iv + 1) = 0.0;
    q(joint_v_index_[leg][1] + 1) = front ? hfe_rad : -hfe_rad;
    q(joint_v_index_[leg][2] + 1) = front ? kfe_rad : -kfe_rad;
  }
  // Put the lowest ankle at z = 0.
  pinocchio::Data d(impl_->model);
  pinocchio::framesForwardKinematics(impl_->model, d, q);
  double min_z = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    min_z = std::min(min_z, d.oMf[impl_->ankle_frame[static_cast<size_t>(leg)]].translation().z());
  }
  q(2) = -min_z;
  return q;
}

}  // namespace sf::host
