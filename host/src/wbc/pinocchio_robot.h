// The Pinocchio model behind RobotModel, for code that needs the model itself rather than
// the controller's view of it (the TSID comparison benchmark builds its RobotWrapper on it,
// so both controllers solve for the very same robot). Defined in robot_model.cpp, the one
// Pinocchio translation unit of the controller.
#pragma once

#include <string>

#include "pinocchio/multibody/model.hpp"
#include "sf/host/robot_params.h"

namespace sf::host {

// URDF + free-flyer root, gravity from params, and per leg the foot module as a point-like
// body at the ankle centre with an operational frame "<LEG>_ANKLE" there (the contact
// point). Throws ConfigError on a missing URDF, frame or a wrong joint count.
pinocchio::Model build_pinocchio_robot(const RobotParams &params);

// "<LEG>_ANKLE" for leg 0..3 in canonical order.
std::string ankle_frame_name(int leg);

}  // namespace sf::host
