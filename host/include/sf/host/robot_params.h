// Robot parameters shared with the bench: hil_sim/world/robot/anymal_sf.yaml is the single
// source (URDF, foot mass, ankle centre, ankle range of motion, torque limit). The host reads
// the same file so controller and simulation cannot disagree.
#pragma once

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <string>

#include "sf/protocol.hpp"

namespace sf::host {

// Canonical leg order everywhere in the host: the protocol's feet (leg k is node k + 1).
constexpr int kNumLegs = proto::kNumFeet;
constexpr int kJointsPerLeg = 3;
constexpr int kNumJoints = kNumLegs * kJointsPerLeg;
inline constexpr const std::array<const char *, kNumLegs> &kLegNames = proto::kFeetNames;
constexpr std::array<const char *, kJointsPerLeg> kJointNames = {"HAA", "HFE", "KFE"};

struct RobotParams {
  std::string urdf_path;  // resolved absolute path
  std::string foot_frame = "FOOT";
  double torque_limit_nm = 80.0;
  double foot_mass_kg = 0.314;
  Eigen::Vector3d ankle_center_in_foot_frame_m = Eigen::Vector3d::Zero();
  double ankle_pitch_max_rad = 0.0;
  double ankle_roll_max_rad = 0.0;
  double sole_length_m = 0.0;
  double sole_width_m = 0.0;
  double gravity_mps2 = 9.80665;
};

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the robot parameter file; package paths resolve under <share_dir>/<package>/.
// Throws ConfigError naming the file and the key on a missing or invalid entry.
RobotParams load_robot_params(const std::string &yaml_path, const std::string &share_dir);

// Build-time defaults (CMake): the shared parameter file and the cmeel prefix's share/.
std::string default_robot_params_path();
std::string default_share_dir();

}  // namespace sf::host
