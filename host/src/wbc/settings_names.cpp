// Names of the controller's settings as written in configuration files (footd's YAML), in
// their own translation unit so the configuration parser links without the controller.
#include "sf/host/qp_backend.h"
#include "sf/host/wbc.h"

namespace sf::host {

const char *controller_mode_name(ControllerMode m) {
  return m == ControllerMode::kStandard ? "standard" : "terrain_aware";
}

bool parse_controller_mode(const std::string &s, ControllerMode &out) {
  if (s == "standard") {
    out = ControllerMode::kStandard;
  } else if (s == "terrain_aware") {
    out = ControllerMode::kTerrainAware;
  } else {
    return false;
  }
  return true;
}

const char *qp_solver_name(QpSolverKind kind) { return kind == QpSolverKind::kEiquadprog ? "eiquadprog" : "proxsuite"; }

bool parse_qp_solver(const std::string &name, QpSolverKind &out) {
  if (name == "eiquadprog") {
    out = QpSolverKind::kEiquadprog;
  } else if (name == "proxsuite") {
    out = QpSolverKind::kProxsuite;
  } else {
    return false;
  }
  return true;
}

}  // namespace sf::host
