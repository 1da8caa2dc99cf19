// MuJoCo indices of everything the world addresses by name (private to sf_world).
#pragma once

#include <array>

#include "sf/world/world.hpp"

namespace sf::world {

struct World::Ids {
  std::array<int, kJoints> qpos{}, dof{}, actuator{};
  int base_qpos = 0, base_dof = 0, base_body = 0;
  struct Leg {
    int sole_geom = -1, sole_body = -1, shank_site = -1;
    int pitch_qpos = 0, roll_qpos = 0;
    double pitch_stop_rad = 0.0, roll_stop_rad = 0.0;
    int foot_site = -1, ft_site = -1;
    int sole_acc = 0, sole_gyro = 0, shank_acc = 0, shank_gyro = 0, force = 0, torque = 0;
  };
  std::array<Leg, kLegs> legs{};
  int variable_plank_mocap = -1;
  int torso_acc = 0, torso_gyro = 0;
};

}  // namespace sf::world
