#include "sf/world/pd_hold.hpp"

#include <algorithm>

namespace sf::world {

JointArray pd_hold_torques(const PdGains &gains, const JointArray &target_rad, const JointTruth &joints) {
  JointArray tau{};
  for (int k = 0; k < kJoints; ++k) {
    const double t = gains.kp_nm_per_rad * (target_rad[k] - joints.position_rad[k]) -
                     gains.kd_nms_per_rad * joints.velocity_radps[k];
    tau[k] = std::clamp(t, -gains.torque_limit_nm, gains.torque_limit_nm);
  }
  return tau;
}

JointArray stance_joints(const Posture &p) {
  JointArray q{};
  for (int l = 0; l < kLegs; ++l) {
    const bool front = l < 2;
    const bool left = (l % 2) == 0;
    // HAA axes point forward on every leg: + abducts the left legs and adducts the right.
    q[3 * l + 0] = left ? p.haa_left_rad : -p.haa_right_rad;
    q[3 * l + 1] = front ? p.bend_rad : -p.bend_rad;
    q[3 * l + 2] = front ? -p.bend_rad - p.shank_tilt_front_rad : p.bend_rad + p.shank_tilt_hind_rad;
  }
  return q;
}

}  // namespace sf::world
