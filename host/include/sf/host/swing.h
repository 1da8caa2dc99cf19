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
};

struct SwingSample {
  Eigen::Vector3d pos, vel, acc;
};

// Sample at phase s in [0, 1] of a swing from p0 to p1 lasting duration_s.
SwingSample swing_sample(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, double s, double duration_s,
                         const SwingSettings &st);

}  // namespace sf::host
