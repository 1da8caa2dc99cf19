// The bench's own joint PD for passive mode (no host): holds the drives at a target posture
// so the sensing chain can be validated alone. Same law ANYmal's drives run in joint
// position mode: tau = kp (q* - q) - kd qd, clamped to the drive limit.
#pragma once

#include "sf/world/world.hpp"

namespace sf::world {

struct PdGains {
  double kp_nm_per_rad = 300.0;
  double kd_nms_per_rad = 8.0;
  double torque_limit_nm = 80.0;
};

JointArray pd_hold_torques(const PdGains &gains, const JointArray &target_rad, const JointTruth &joints);

// A standing posture with the knees bent inwards (front HFE > 0, hind HFE < 0) by bend_rad
// at the hips. shank_tilt_*_rad = 0 keeps the shanks vertical (the feet's neutral angle);
// > 0 tilts them so the feet move away from the body centre along x (front feet forward,
// hind feet back), which the V planks in pitch need to keep the ankles inside their ROM.
// haa_*_rad > 0 abducts (feet outwards) the left / right legs.
struct Posture {
  double bend_rad = 0.6;
  double shank_tilt_front_rad = 0.0;
  double shank_tilt_hind_rad = 0.0;
  double haa_left_rad = 0.0;
  double haa_right_rad = 0.0;
};
JointArray stance_joints(const Posture &posture);

}  // namespace sf::world
