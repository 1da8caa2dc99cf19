// A bench scenario (YAML): terrain, start pose, controller mode, duration, faults, seed and
// outputs. Loading validates every key; an error names the key and what is wrong with it.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sf/bus/sim_bus.hpp"
#include "feet.hpp"  // FootFault
#include "sf/world/pd_hold.hpp"
#include "sf/world/terrain.hpp"

namespace sf::bench {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ControllerMode { passive, host };

struct BusFault {
  std::string bus;  // "foot" or "robot"
  sf::bus::Fault fault;
};

struct BaseNoise {  // standard deviations of the base state estimator's white noise
  double position_m = 0.0;
  double orientation_rad = 0.0;
  double linear_velocity_mps = 0.0;
  double angular_velocity_radps = 0.0;
};

// What the bench sends as the base state on the robot bus: nothing (a real robot's bus has no
// such frames: the host estimates it from TorsoImu, JointState and the feet), or truth plus
// base_noise as BaseStatePose/BaseStateTwist, for diagnosis (robot_bus.base_state: truth).
enum class BaseStateFrames { none, truth };

struct Scenario {
  std::string name;
  std::string path;
  uint64_t seed = 1;
  double duration_s = 5.0;
  sf::world::TerrainSpec terrain;
  sf::world::StartPose start;
  sf::world::Posture posture;
  ControllerMode mode = ControllerMode::passive;
  sf::world::PdGains gains;
  double host_timeout_s = 10.0;
  BaseNoise base_noise;
  BaseStateFrames base_state = BaseStateFrames::none;
  std::vector<BusFault> faults;
  std::vector<FootFault> foot_faults;
  std::string feet_dir;  // feet.images: folder with LF.img .. RH.img; empty = no feet
  bool write_candump = true;
  bool write_truth_csv = true;
};

Scenario load_scenario(const std::string &path);
Scenario parse_scenario(const std::string &yaml_text, const std::string &origin);

}  // namespace sf::bench
