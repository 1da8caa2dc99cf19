// Footholds and swing trajectories of the locomotion layer.
//
// Foothold (inverted pendulum / capture point, Raibert-style), in W:
//   p = p_hip + v_cmd * T_stance / 2 + clamp(sqrt(h / g) * (v - v_cmd), feedback_max)
// p_hip is the leg's nominal stance point under the hip at the predicted touch-down time,
// v the measured and v_cmd the commanded horizontal CoM velocity, h the CoM height. The
// step from p_hip is then clamped to the leg's workspace radius. The height is the
// terrain's, from the last stance footholds (no exteroception, as in the paper).
//
// Swing (quintic in x, y: zero velocity and acceleration at both ends; two cubic Hermite
// pieces in z meeting at the apex with zero vertical velocity): lift-off with the given
// upward speed, apex `apex_m` above the higher end point at mid-swing, touch-down with the
// given downward speed. Position and velocity are continuous.
#pragma once

#include <Eigen/Core>

namespace sf::host {

struct FootholdSettings {
  double feedback_max_m = 0.12;  // clamp of the capture-point feedback term
  double reach_max_m = 0.22;     // workspace: horizontal distance from the nominal point
};

// The foothold of one leg (z left as p_hip's; the caller sets the terrain height).
Eigen::Vector3d raibert_foothold(const Eigen::Vector3d &p_hip_w, const Eigen::Vector2d &v_cmd_w,
                                 const Eigen::Vector2d &v_meas_w, double stance_duration_s, double com_height_m,
                                 double gravity_mps2, const FootholdSettings &s);

struct SwingSettings {
  double apex_m = 0.10;
  double liftoff_speed_mps = 0.3;
  double touchdown_speed_mps = 0.15;
  // Drive speed: a swing whose joint speeds would pass this share of the drives' limits gets
  // a lower apex (not below min_apex_m). With the full 0.1 m in 0.25 s, the knee needed
  // 6-7 rad/s of its 7.5 at the reference alone, so the WBC's joint-velocity bounds cut the
  // swing task every step and the level's least squares lifted the foot with the whole body
  // (2x the robot's weight on the stance feet, measured).
  double joint_speed_fraction = 0.6;
  double min_apex_m = 0.04;
};

struct SwingSample {
  Eigen::Vector3d pos, vel, acc;
};

// The highest apex (<= s.apex_m, >= s.min_apex_m) at which the swing from p0 to p1 keeps every
// joint of the leg within joint_speed_fraction of its speed limit, the foot velocity mapped
// to joint speeds through the leg's Jacobian at lift-off (3 x 3, foot velocity over the leg's
// joint velocities; the base taken as still). Returns min_apex_m when even that is too fast.
double drive_limited_apex(const Eigen::Matrix3d &leg_jacobian, const Eigen::Vector3d &joint_speed_limit_radps,
                          const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, double duration_s,
                          const SwingSettings &s);

// Sample at phase s in [0, 1] of a straight minimum-jerk move from p0 to p1 lasting
// duration_s (zero velocity and acceleration at both ends): a stumble's retraction.
SwingSample straight_move(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, double s, double duration_s);

// Sample at phase s in [0, 1] of a swing from p0 to p1 lasting duration_s.
SwingSample swing_sample(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, double s, double duration_s,
                         const SwingSettings &st);

}  // namespace sf::host
