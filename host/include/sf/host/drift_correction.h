// Foot pose drift correction, paper eq. 3-6.
//
// Convention: every rotation here maps body coordinates to world coordinates (R_WF maps
// foot-frame vectors into W). The paper writes the passive form q_FW = q_FA ⊗ q_AS ⊗ q_SW;
// in the active form used here the ankle chain is
//     R_WF = R_WS · Ry(pitch) · Rx(roll)                                   (eq. 4)
// and the foot filter's estimate lives in a world frame W' that differs from the robot's W
// by a yaw rotation only:
//     R_WF = Rz(yaw) · R_W'F                                              (eq. 3)
// Equating both (eq. 5-6) gives three equations in (roll, pitch, yaw). Ry·Rx has a zero in
// row 1, column 0, so yaw must satisfy  s_y · Rz(yaw) · f_x = 0  with s_y the shank's y axis
// in W and f_x the foot's x axis in W': P cos(yaw) + Q sin(yaw) = -R, two solutions.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sf::host {

struct AnkleLimits {
  double pitch_max_rad = 25.0 * M_PI / 180.0;  // symmetric: |pitch| <= pitch_max
  double roll_max_rad = 15.0 * M_PI / 180.0;
};

struct AnkleSolution {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;  // Rz(yaw) maps W' to W
  bool within_limits = false;
};

enum class DriftStatus {
  kCorrected,         // exactly one solution inside the ankle limits: its yaw was adopted
  kAmbiguous,         // both solutions inside the limits: the drift is not corrected
  kNoneWithinLimits,  // neither solution is an ankle configuration: not corrected
  kSingular,          // foot x axis (near) vertical: yaw is unobservable, not corrected
};

struct DriftResult {
  DriftStatus status = DriftStatus::kSingular;
  AnkleSolution solutions[2];
  double yaw_drift_rad = 0.0;  // the W'->W yaw in use after this update
  Eigen::Quaterniond q_wf;     // corrected foot orientation R_WF
};

// Both solutions of eq. 6 for a shank orientation R_WS (leg kinematics) and the filter's
// R_W'F. Returns false when the problem is singular (|(P, Q)| below singular_tol).
bool solve_ankle_constraint(const Eigen::Matrix3d &r_ws, const Eigen::Matrix3d &r_w1f, const AnkleLimits &limits,
                            AnkleSolution out[2], double singular_tol = 1e-6);

// Per-foot drift state: keeps the last adopted yaw so an ambiguous update holds it.
class DriftCorrector {
 public:
  explicit DriftCorrector(AnkleLimits limits = {}) : limits_(limits) {}
  DriftResult update(const Eigen::Quaterniond &q_ws, const Eigen::Quaterniond &q_w1f);
  double yaw_drift_rad() const { return yaw_drift_rad_; }
  void reset() { yaw_drift_rad_ = 0.0; }

 private:
  AnkleLimits limits_;
  double yaw_drift_rad_ = 0.0;
};

// Surface normal n (foot z axis in W) and tangent basis T = [t_h, t_l]: t_h is the torso's
// heading (base x axis) projected onto the plane orthogonal to n, t_l = n x t_h.
struct SurfaceFrame {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d t_h = Eigen::Vector3d::UnitX();
  Eigen::Vector3d t_l = Eigen::Vector3d::UnitY();
};

SurfaceFrame surface_frame(const Eigen::Vector3d &normal, const Eigen::Matrix3d &r_wb);

}  // namespace sf::host
