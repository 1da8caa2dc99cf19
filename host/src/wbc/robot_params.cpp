#include "sf/host/robot_params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

namespace sf::host {
namespace {

YAML::Node require(const YAML::Node &parent, const std::string &key, const std::string &where,
                   const std::string &file) {
  const YAML::Node n = parent[key];
  if (!n) throw ConfigError(file + ": missing key '" + where + key + "'");
  return n;
}

double positive(const YAML::Node &parent, const std::string &key, const std::string &where, const std::string &file) {
  const double v = require(parent, key, where, file).as<double>();
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw ConfigError(file + ": '" + where + key + "' must be a positive number, got " + std::to_string(v));
  }
  return v;
}

double symmetric_range_rad(const YAML::Node &parent, const std::string &key, const std::string &where,
                           const std::string &file) {
  const YAML::Node n = require(parent, key, where, file);
  if (!n.IsSequence() || n.size() != 2) {
    throw ConfigError(file + ": '" + where + key + "' must be [min, max] in degrees");
  }
  const double lo = n[0].as<double>(), hi = n[1].as<double>();
  if (!(lo < 0.0 && hi > 0.0) || std::abs(lo + hi) > 1e-9) {
    throw ConfigError(file + ": '" + where + key + "' must be symmetric about 0 (the drift correction assumes it)");
  }
  return hi * M_PI / 180.0;
}

}  // namespace

RobotParams load_robot_params(const std::string &yaml_path, const std::string &share_dir) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile &) {
    throw ConfigError(yaml_path + ": cannot read the robot parameter file");
  } catch (const YAML::Exception &e) {
    throw ConfigError(yaml_path + ": YAML error: " + e.what());
  }
  RobotParams p;
  try {
    const YAML::Node urdf = require(root, "urdf", "", yaml_path);
    const std::string package = require(urdf, "package", "urdf.", yaml_path).as<std::string>();
    const std::string rel = require(urdf, "path", "urdf.", yaml_path).as<std::string>();
    p.urdf_path = share_dir + "/" + package + "/" + rel;
    if (!std::ifstream(p.urdf_path).good()) {
      throw ConfigError(yaml_path + ": URDF '" + p.urdf_path + "' (urdf.package/urdf.path) not found");
    }
    p.foot_frame = require(urdf, "foot_frame", "urdf.", yaml_path).as<std::string>();
    const YAML::Node legs = require(urdf, "legs", "urdf.", yaml_path);
    for (int i = 0; i < kNumLegs; ++i) {
      if (!legs.IsSequence() || legs.size() != kNumLegs || legs[i].as<std::string>() != kLegNames[i]) {
        throw ConfigError(yaml_path + ": 'urdf.legs' must be [LF, RF, LH, RH]");
      }
    }
    p.torque_limit_nm = positive(require(root, "actuators", "", yaml_path), "torque_limit_nm", "actuators.", yaml_path);
    const YAML::Node foot = require(root, "foot", "", yaml_path);
    p.foot_mass_kg = positive(foot, "mass_kg", "foot.", yaml_path);
    const YAML::Node ankle_c = require(foot, "ankle_center_in_foot_frame_m", "foot.", yaml_path);
    if (!ankle_c.IsSequence() || ankle_c.size() != 3) {
      throw ConfigError(yaml_path + ": 'foot.ankle_center_in_foot_frame_m' must be [x, y, z]");
    }
    for (int i = 0; i < 3; ++i) p.ankle_center_in_foot_frame_m(i) = ankle_c[i].as<double>();
    const YAML::Node ankle = require(foot, "ankle", "foot.", yaml_path);
    p.ankle_pitch_max_rad = symmetric_range_rad(ankle, "pitch_range_deg", "foot.ankle.", yaml_path);
    p.ankle_roll_max_rad = symmetric_range_rad(ankle, "roll_range_deg", "foot.ankle.", yaml_path);
    const YAML::Node sole = require(foot, "sole", "foot.", yaml_path);
    const YAML::Node size = require(sole, "size_m", "foot.sole.", yaml_path);
    if (!size.IsSequence() || size.size() != 2) {
      throw ConfigError(yaml_path + ": 'foot.sole.size_m' must be [length, width]");
    }
    p.sole_length_m = size[0].as<double>();
    p.sole_width_m = size[1].as<double>();
    if (const YAML::Node sim = root["simulation"]; sim && sim["gravity_mps2"]) {
      p.gravity_mps2 = positive(sim, "gravity_mps2", "simulation.", yaml_path);
    }
  } catch (const YAML::Exception &e) {
    throw ConfigError(yaml_path + ": wrong value type: " + e.what());
  }
  return p;
}

std::string default_robot_params_path() { return SF_DEFAULT_ROBOT_PARAMS; }
std::string default_share_dir() { return SF_DEFAULT_SHARE_DIR; }

}  // namespace sf::host
