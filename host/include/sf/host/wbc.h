// Hierarchical whole-body controller (paper Sec. II-C, Table II) on the strict HQP.
//   priority 0: floating-base EoM, no contact motion (+ lambda = 0 in swing), torque limits,
//               friction pyramid (eq. 7-9) on per-contact normals
//   priority 1: CoM linear and base angular motion (PD + feed-forward), swing-leg tracking
//   priority 2: contact force optimisation (eq. 10-11)
//               joint ranges and drive velocity limits as joint-acceleration bounds
// On a tick where priority 0 has no exact solution, optionally a relaxed hierarchy
// (contact_relaxation.h, WbcSettings::relax_contact_motion).
// Modes (switchable between two ticks):
//   standard       every contact uses the plane-fit normal, gamma = 1 (force minimisation)
//   terrain-aware  every contact uses its sensed normal (plane normal when the foot has none),
//                  gamma from the settings (default 0.25)
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>

#include "sf/host/contact_relaxation.h"
#include "sf/host/drift_correction.h"
#include "sf/host/hqp.h"
#include "sf/host/plane_fit.h"
#include "sf/host/robot_model.h"
#include "sf/host/wbc_tasks.h"

namespace sf::host {

enum class ControllerMode { kStandard, kTerrainAware };
const char *controller_mode_name(ControllerMode m);
bool parse_controller_mode(const std::string &s, ControllerMode &out);

struct PdGains {
  double kp = 0.0;  // 1/s^2
  double kd = 0.0;  // 1/s
};

struct WbcSettings {
  double mu = 0.5;
  double lambda_min_n = 5.0;
  double torque_limit_nm = 80.0;
  double gamma = 0.25;
  PdGains com{100.0, 20.0};
  PdGains base_angular{150.0, 25.0};
  PdGains swing{400.0, 40.0};
  // Swing-leg rows' weight against the base's (CoM, angular) in priority 1's least squares.
  // Where the level cannot meet every task (a swing the drives' speed limits cut, a swing
  // foot caught on a stone), 1 traded the base's motion for the feet's: the stance feet
  // pushed the body up (2x its weight) and it lost its footing. 0.3: 21 of 48 terrain walks
  // (8 walks x 2 controllers x seeds 1-6) walked against 18, measured (0.5 on seeds 1-3 and
  // 0.1 on seed 1: fewer).
  double swing_weight = 0.3;
  // On a tick where priority 0 cannot be met exactly: solve the relaxed hierarchy of
  // contact_relaxation.h (dynamics and limits hard, the stance feet's no-motion rows least
  // squares) instead of taking the strict HQP's slack solution. Off (Table II strictly): on the
  // walk sweep (4 terrain walks x 2 controllers x seeds 1-6) 20 of 48 walked with it, 21
  // strict; mean time to a fall or the end 11.05 s against 11.31 s.
  bool relax_contact_motion = false;
  JointLimitSettings joint_limits;  // joint ranges and drive velocity limits (URDF), priority 0
  QpSolverKind solver = QpSolverKind::kEiquadprog;
  ControllerMode mode = ControllerMode::kTerrainAware;
};

// One value per leg, every element set: `std::array<Eigen::Vector3d, N> a{}` leaves Eigen's
// elements uninitialised (their default constructor does nothing).
template <typename T>
std::array<T, kNumLegs> per_leg(const T &value) {
  std::array<T, kNumLegs> a;
  a.fill(value);
  return a;
}

// Desired motion (the motion generator's output): positions, velocities and feed-forward
// accelerations, all in W.
struct WbcReference {
  Eigen::Vector3d com_pos_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_vel_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acc_w = Eigen::Vector3d::Zero();
  Eigen::Quaterniond base_quat_wb = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_angvel_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angacc_w = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kNumLegs> foot_pos_w = per_leg<Eigen::Vector3d>(Eigen::Vector3d::Zero());
  std::array<Eigen::Vector3d, kNumLegs> foot_vel_w = per_leg<Eigen::Vector3d>(Eigen::Vector3d::Zero());
  std::array<Eigen::Vector3d, kNumLegs> foot_acc_w = per_leg<Eigen::Vector3d>(Eigen::Vector3d::Zero());
};

struct ContactInput {
  ContactMask in_contact{true, true, true, true};
  std::array<Eigen::Vector3d, kNumLegs> sensed_normal_w = per_leg<Eigen::Vector3d>(Eigen::Vector3d::UnitZ());
  std::array<bool, kNumLegs> sensed_normal_valid{};
  // The drift-corrected sole orientation F -> W the normal came from (for logs; the WBC
  // itself uses only the normal).
  std::array<Eigen::Quaterniond, kNumLegs> sensed_q_wf = per_leg(Eigen::Quaterniond::Identity());
  // Walking: upper bound on each contact's normal force (gradual loading / unloading; inf =
  // none) and contact damping (a slipping foot's stiffer leg; 0 = no contact motion).
  std::array<double, kNumLegs> max_normal_force_n = per_leg(std::numeric_limits<double>::infinity());
  std::array<double, kNumLegs> contact_damping_per_s = per_leg(0.0);
};

struct WbcOutput {
  bool ok = false;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kNx);  // [qdd; lambda]
  std::array<double, kNumJoints> torque_nm{};      // canonical leg order, HAA HFE KFE
  std::array<SurfaceFrame, kNumLegs> frames{};     // the normals/bases the pyramid used
  Eigen::Vector3d plane_normal_w = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d plane_centroid_w = Eigen::Vector3d::Zero();  // the fitted points' centroid
  PlaneFitStatus plane_status = PlaneFitStatus::kHeldTooFewPoints;
  double gamma = 1.0;
  // This tick's solution is the relaxed hierarchy's (priority 0 could not be met exactly),
  // and by how much the stance feet's no-motion rows were missed there (m^2/s^4).
  bool contact_motion_relaxed = false;
  double contact_motion_residual_sq = 0.0;
};

class WholeBodyController {
 public:
  WholeBodyController(RobotModel &model, const WbcSettings &settings);

  // One control tick: model terms at (q, v), tasks, HQP, torques. Returns out.ok. No heap
  // allocation.
  bool update(const VectorQ &q, const VectorV &v, const ContactInput &contacts, const WbcReference &ref,
              WbcOutput &out);
  // The same in two steps, for callers that need the kinematics in between (the daemon's
  // drift correction needs the shank orientations before the normals are known).
  void update_model(const VectorQ &q, const VectorV &v) { model_.update(q, v); }
  bool solve(const ContactInput &contacts, const WbcReference &ref, WbcOutput &out);

  void set_mode(ControllerMode m) { settings_.mode = m; }
  ControllerMode mode() const { return settings_.mode; }
  void set_gamma(double g) { settings_.gamma = g; }
  const WbcSettings &settings() const { return settings_; }
  // The strict Table II problem of the last tick (solved every tick, relaxed or not).
  const HierarchicalQp &hqp() const { return hqp_; }
  // The joint-acceleration bounds of the last tick (joint ranges, drive velocity limits).
  const JointAccelerationBounds &joint_bounds() const { return joint_bounds_; }
  RobotModel &model() { return model_; }

 private:
  void build_tasks(const ContactInput &contacts, const WbcReference &ref, WbcOutput &out);
  bool solve_relaxed(const ContactMask &c, WbcOutput &out);

  RobotModel &model_;
  WbcSettings settings_;
  HierarchicalQp hqp_;
  std::unique_ptr<HierarchicalQp> relaxed_hqp_;  // only with settings_.relax_contact_motion
  PlaneFit plane_fit_;
  Eigen::Matrix<double, 3, kNumLegs> contact_points_;
  JointAccelerationBounds joint_bounds_;
};

}  // namespace sf::host
