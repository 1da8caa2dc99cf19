// Scenario validation: a small schema walker over yaml-cpp nodes that knows the dotted path
// of every value, so errors read "scenario x.yaml: key 'terrain.slopes_deg': ...".
#include "scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sf/protocol.hpp"

namespace sf::bench {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class Node {
 public:
  Node(YAML::Node node, std::string path, const std::string &origin)
      : node_(std::move(node)), path_(std::move(path)), origin_(origin) {}

  [[noreturn]] void fail(const std::string &what) const {
    throw ScenarioError("scenario " + origin_ + ": key '" + path_ + "': " + what);
  }
  bool has(const std::string &key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }
  Node child(const std::string &key) const {
    return Node(node_[key], path_.empty() ? key : path_ + "." + key, origin_);
  }
  Node require(const std::string &key) const {
    if (!has(key)) child(key).fail("missing (required)");
    return child(key);
  }
  void only(const std::set<std::string> &allowed) const {
    if (!node_.IsMap()) fail("expected a mapping");
    // yaml-cpp keeps both entries of a key given twice and lookups see the first, so the
    // second value would be dropped silently.
    std::map<std::string, int> first_line;
    for (const auto &kv : node_) {
      if (!kv.first.IsScalar()) fail("keys must be plain names (found a key that is a list, map or null)");
      const std::string key = kv.first.Scalar();
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = first_line.emplace(key, line);
      if (!fresh)
        child(key).fail("given twice, on lines " + std::to_string(it->second) + " and " + std::to_string(line));
      if (!allowed.count(key)) {
        std::string list;
        for (const auto &a : allowed) list += (list.empty() ? "" : ", ") + a;
        child(key).fail("unknown key (allowed here: " + list + ")");
      }
    }
  }
  double number(double lo, double hi) const {
    double v = 0.0;
    if (!node_.IsScalar()) fail("expected a number");
    try {
      v = node_.as<double>();
    } catch (const YAML::Exception &) {
      fail("expected a number, got '" + node_.Scalar() + "'");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream o;
      o << "value " << v << " is outside [" << lo << ", " << hi << "]";
      fail(o.str());
    }
    return v;
  }
  double number(const std::string &key, double def, double lo, double hi) const {
    return has(key) ? child(key).number(lo, hi) : def;
  }
  uint64_t integer(uint64_t lo, uint64_t hi) const {
    if (!node_.IsScalar()) fail("expected an integer");
    uint64_t v = 0;
    try {
      v = node_.as<uint64_t>();
    } catch (const YAML::Exception &) {
      fail("expected a non-negative integer, got '" + node_.Scalar() + "'");
    }
    if (v < lo || v > hi)
      fail("value " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  bool boolean(const std::string &key, bool def) const {
    if (!has(key)) return def;
    try {
      return node_[key].as<bool>();
    } catch (const YAML::Exception &) {
      child(key).fail("expected true or false");
    }
  }
  std::string choice(const std::set<std::string> &options) const {
    if (!node_.IsScalar()) fail("expected a string");
    const std::string v = node_.Scalar();
    if (!options.count(v)) {
      std::string list;
      for (const auto &o : options) list += (list.empty() ? "" : ", ") + o;
      fail("'" + v + "' is not one of: " + list);
    }
    return v;
  }
  std::vector<double> numbers(size_t count, double lo, double hi) const {
    if (!node_.IsSequence() || node_.size() != count) fail("expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i)
      out.push_back(Node(node_[i], path_ + "[" + std::to_string(i) + "]", origin_).number(lo, hi));
    return out;
  }
  const YAML::Node &raw() const { return node_; }
  const std::string &path() const { return path_; }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string &origin_;
};

void parse_terrain(const Node &t, sf::world::TerrainSpec &spec) {
  t.only({"type", "friction", "direction", "slopes_deg", "block_height_m", "side", "ramp_rate_degps", "ramp_max_deg",
          "tube_diameter_m", "tube_length_m", "stone_spacing_m", "stone_radius_m", "stone_area_m"});
  using sf::world::TerrainType;
  const std::string type =
      t.require("type").choice({"flat", "blocks", "v_planks", "variable_pitch", "sewer_tube", "stones"});
  sf::world::parse_terrain_type(type, spec.type);
  spec.friction = t.number("friction", spec.friction, 0.05, 2.0);
  const bool planks = spec.type == TerrainType::v_planks || spec.type == TerrainType::variable_pitch;
  auto only_for = [&](const char *key, bool ok, const char *types) {
    if (t.has(key) && !ok) t.child(key).fail(std::string("only applies to terrain ") + types);
  };
  only_for("direction", planks, "v_planks, variable_pitch");
  only_for("slopes_deg", planks, "v_planks, variable_pitch");
  only_for("block_height_m", spec.type == TerrainType::blocks, "blocks");
  only_for("side", spec.type == TerrainType::blocks, "blocks");
  only_for("ramp_rate_degps", spec.type == TerrainType::variable_pitch, "variable_pitch");
  only_for("ramp_max_deg", spec.type == TerrainType::variable_pitch, "variable_pitch");
  for (const char *k : {"tube_diameter_m", "tube_length_m"})
    only_for(k, spec.type == TerrainType::sewer_tube, "sewer_tube");
  for (const char *k : {"stone_spacing_m", "stone_radius_m", "stone_area_m"})
    only_for(k, spec.type == TerrainType::stones, "stones");
  if (t.has("direction"))
    spec.direction = t.child("direction").choice({"pitch", "roll"}) == "roll" ? sf::world::SlopeDirection::roll
                                                                              : sf::world::SlopeDirection::pitch;
  if (t.has("slopes_deg")) {
    const auto s = t.child("slopes_deg").numbers(2, 0.0, 45.0);
    spec.slope_a_deg = s[0];
    spec.slope_b_deg = s[1];
  }
  spec.block_height_m = t.number("block_height_m", spec.block_height_m, 0.01, 0.4);
  if (t.has("side"))
    spec.block_side =
        t.child("side").choice({"left", "front"}) == "front" ? sf::world::BlockSide::front : sf::world::BlockSide::left;
  spec.ramp_rate_degps = t.number("ramp_rate_degps", spec.ramp_rate_degps, 0.0, 20.0);
  spec.ramp_max_deg = t.number("ramp_max_deg", spec.ramp_max_deg, 0.0, 60.0);
  spec.tube_diameter_m = t.number("tube_diameter_m", spec.tube_diameter_m, 0.6, 3.0);
  spec.tube_length_m = t.number("tube_length_m", spec.tube_length_m, 1.0, 20.0);
  spec.stone_spacing_m = t.number("stone_spacing_m", spec.stone_spacing_m, 0.05, 2.0);
  if (t.has("stone_radius_m")) {
    const auto r = t.child("stone_radius_m").numbers(2, 0.02, 1.0);
    if (r[0] > r[1]) t.child("stone_radius_m").fail("minimum larger than maximum");
    spec.stone_radius_min_m = r[0];
    spec.stone_radius_max_m = r[1];
  }
  spec.stone_area_m = t.number("stone_area_m", spec.stone_area_m, 0.5, 20.0);
  // one geom per lattice site (terrain.cpp): bound the world's size
  const double sites = 1.16 * (spec.stone_area_m / spec.stone_spacing_m) * (spec.stone_area_m / spec.stone_spacing_m);
  if (spec.type == TerrainType::stones && sites > 5000.0)
    t.child(t.has("stone_spacing_m") ? "stone_spacing_m" : "stone_area_m")
        .fail("stone_area_m / stone_spacing_m gives " + std::to_string(static_cast<long>(sites)) +
              " stones (at most 5000)");
}

void parse_start(const Node &s, Scenario &sc) {
  s.only({"base_xy_m", "base_yaw_deg", "posture", "fit_base_to_terrain", "clearance_m"});
  if (s.has("base_xy_m")) {
    const auto xy = s.child("base_xy_m").numbers(2, -50.0, 50.0);
    sc.start.base_x_m = xy[0];
    sc.start.base_y_m = xy[1];
  }
  sc.start.base_yaw_rad = s.number("base_yaw_deg", 0.0, -180.0, 180.0) * kDeg;
  sc.start.fit_base_to_terrain = s.boolean("fit_base_to_terrain", true);
  sc.start.clearance_m = s.number("clearance_m", sc.start.clearance_m, 0.0, 1.0);
  if (s.has("posture")) {
    const Node p = s.child("posture");
    p.only({"bend_rad", "shank_tilt_front_rad", "shank_tilt_hind_rad", "haa_left_rad", "haa_right_rad"});
    sc.posture.bend_rad = p.number("bend_rad", sc.posture.bend_rad, 0.0, 1.5);
    sc.posture.shank_tilt_front_rad = p.number("shank_tilt_front_rad", 0.0, -0.8, 0.8);
    sc.posture.shank_tilt_hind_rad = p.number("shank_tilt_hind_rad", 0.0, -0.8, 0.8);
    sc.posture.haa_left_rad = p.number("haa_left_rad", 0.0, -0.7, 0.45);
    sc.posture.haa_right_rad = p.number("haa_right_rad", 0.0, -0.7, 0.45);
  }
  sc.start.joints_rad = sf::world::stance_joints(sc.posture);
}

// One `faults:` entry names either a bus (`bus: foot|robot`, kind drop, corrupt, delay or
// bus_off) or a foot (`foot: LF|RF|LH|RH|all`, kind one of sf/emu/mcu_fault.hpp's names),
// with start_s and end_s (for how long) and what the kind needs (probability, delay_s, value).
void parse_bus_fault(const Node &f, Scenario &sc, uint64_t start_ns, uint64_t end_ns) {
  f.only({"bus", "kind", "id", "id_mask", "count", "probability", "start_s", "end_s", "delay_s"});
  BusFault bf;
  bf.bus = f.require("bus").choice({"foot", "robot"});
  const std::string kind = f.require("kind").choice({"drop", "corrupt", "delay", "bus_off"});
  bf.fault.kind = kind == "drop"      ? sf::bus::FaultKind::drop
                  : kind == "corrupt" ? sf::bus::FaultKind::corrupt
                  : kind == "delay"   ? sf::bus::FaultKind::delay
                                      : sf::bus::FaultKind::bus_off;
  if (f.has("id")) {
    if (kind == "bus_off") f.child("id").fail("bus_off takes the whole bus, no id");
    bf.fault.id = static_cast<uint32_t>(f.child("id").integer(0, 0x7FF));
    // id_mask: which ID bits must match (0x00F with id 0x001: every frame of node LF).
    bf.fault.id_mask = static_cast<uint32_t>(f.has("id_mask") ? f.child("id_mask").integer(1, 0x7FF) : 0x7FF);
  } else if (f.has("id_mask")) {
    f.child("id_mask").fail("needs an id");
  }
  if (f.has("count")) {
    if (kind == "bus_off") f.child("count").fail("bus_off takes no count");
    bf.fault.max_frames = f.child("count").integer(1, UINT64_MAX);
  }
  if (kind == "delay") {
    bf.fault.delay_ns = static_cast<uint64_t>(std::llround(f.require("delay_s").number(0.0, 10.0) * 1e9));
  } else if (f.has("delay_s")) {
    f.child("delay_s").fail("only a delay fault takes delay_s");
  }
  bf.fault.probability = f.number("probability", 1.0, 0.0, 1.0);
  bf.fault.start_ns = start_ns;
  bf.fault.end_ns = end_ns;
  sc.faults.push_back(bf);
}

void parse_foot_fault(const Node &f, Scenario &sc, uint64_t start_ns, uint64_t end_ns) {
  f.only({"foot", "kind", "value", "start_s", "end_s"});
  FootFault ff;
  std::set<std::string> feet(sf::proto::kFeetNames.begin(), sf::proto::kFeetNames.end());
  feet.insert("all");
  const std::string foot = f.require("foot").choice(feet);
  for (int l = 0; l < sf::proto::kNumFeet; ++l)
    if (foot == sf::proto::kFeetNames[static_cast<size_t>(l)]) ff.leg = l;
  const Node k = f.require("kind");
  if (!k.raw().IsScalar()) k.fail("expected a fault name");
  const std::optional<sf::emu::McuFault> kind = sf::emu::mcu_fault_from_name(k.raw().Scalar());
  if (!kind) k.fail("unknown foot fault '" + k.raw().Scalar() + "' (one of " + sf::emu::mcu_fault_names() + ")");
  ff.kind = *kind;
  double lo = 0.0, hi = 0.0;
  if (sf::emu::mcu_fault_needs_value(ff.kind, &lo, &hi)) {
    const Node v = f.require("value");
    ff.value = hi > 1.0 ? static_cast<double>(v.integer(static_cast<uint64_t>(lo), static_cast<uint64_t>(hi)))
                        : v.number(lo, hi);
  } else if (f.has("value")) {
    f.child("value").fail("'" + k.raw().Scalar() + "' takes no value");
  }
  if (sf::emu::mcu_fault_is_instant(ff.kind) && f.has("end_s")) {
    f.child("end_s").fail("'" + k.raw().Scalar() + "' is instant: no end_s");
  }
  ff.start_ns = start_ns;
  ff.end_ns = end_ns;
  sc.foot_faults.push_back(ff);
}

void parse_faults(const Node &list, Scenario &sc) {
  if (!list.raw().IsSequence()) list.fail("expected a list of faults");
  for (size_t i = 0; i < list.raw().size(); ++i) {
    const Node f(list.raw()[i], list.path() + "[" + std::to_string(i) + "]", sc.path);
    if (!list.raw()[i].IsMap()) f.fail("expected a mapping (bus: or foot:, kind:, start_s:, ...)");
    if (f.has("bus") == f.has("foot")) f.fail("needs exactly one of 'bus' and 'foot'");
    const double start = f.number("start_s", 0.0, 0.0, 1e6);
    const double end = f.number("end_s", 1e6, 0.0, 1e6);
    if (end <= start) f.child("end_s").fail("must be after start_s");
    const uint64_t start_ns = static_cast<uint64_t>(std::llround(start * 1e9));
    const uint64_t end_ns = f.has("end_s") ? static_cast<uint64_t>(std::llround(end * 1e9)) : UINT64_MAX;
    if (f.has("bus")) {
      parse_bus_fault(f, sc, start_ns, end_ns);
    } else {
      parse_foot_fault(f, sc, start_ns, end_ns);
    }
  }
}

Scenario parse_document(const std::string &text, const std::string &origin) {
  Scenario sc;
  sc.path = origin;
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception &e) {
    throw ScenarioError("scenario " + origin + ": not valid YAML: " + e.what());
  }
  const Node root(doc, "", sc.path);
  if (!doc.IsMap()) throw ScenarioError("scenario " + origin + ": expected a YAML mapping");
  root.only({"name", "seed", "duration_s", "terrain", "start", "controller", "robot_bus", "feet", "faults", "outputs"});
  const Node name = root.require("name");
  if (!name.raw().IsScalar()) name.fail("expected a string");
  sc.name = name.raw().Scalar();
  sc.seed = root.has("seed") ? root.child("seed").integer(0, UINT64_MAX) : 1;
  sc.duration_s = root.require("duration_s").number(0.0025, 3600.0);
  parse_terrain(root.require("terrain"), sc.terrain);
  sc.terrain.seed = sc.seed;
  sc.start.joints_rad = sf::world::stance_joints(sc.posture);
  if (root.has("start")) parse_start(root.child("start"), sc);
  if (root.has("controller")) {
    const Node c = root.child("controller");
    c.only({"mode", "kp_nm_per_rad", "kd_nms_per_rad", "host_timeout_s"});
    if (c.has("mode"))
      sc.mode = c.child("mode").choice({"passive", "host"}) == "host" ? ControllerMode::host : ControllerMode::passive;
    sc.gains.kp_nm_per_rad = c.number("kp_nm_per_rad", sc.gains.kp_nm_per_rad, 0.0, 5000.0);
    sc.gains.kd_nms_per_rad = c.number("kd_nms_per_rad", sc.gains.kd_nms_per_rad, 0.0, 200.0);
    sc.host_timeout_s = c.number("host_timeout_s", sc.host_timeout_s, 0.01, 600.0);
  }
  if (root.has("robot_bus")) {
    const Node r = root.child("robot_bus");
    r.only({"base_noise", "base_state"});
    if (r.has("base_state"))
      sc.base_state =
          r.child("base_state").choice({"none", "truth"}) == "truth" ? BaseStateFrames::truth : BaseStateFrames::none;
    if (r.has("base_noise")) {
      const Node n = r.child("base_noise");
      n.only({"position_m", "orientation_rad", "linear_velocity_mps", "angular_velocity_radps"});
      sc.base_noise.position_m = n.number("position_m", 0.0, 0.0, 1.0);
      sc.base_noise.orientation_rad = n.number("orientation_rad", 0.0, 0.0, 1.0);
      sc.base_noise.linear_velocity_mps = n.number("linear_velocity_mps", 0.0, 0.0, 5.0);
      sc.base_noise.angular_velocity_radps = n.number("angular_velocity_radps", 0.0, 0.0, 5.0);
    }
  }
  if (root.has("feet")) {
    const Node f = root.child("feet");
    f.only({"images"});
    const Node images = f.require("images");
    if (!images.raw().IsScalar()) images.fail("expected a folder path");
    sc.feet_dir = images.raw().Scalar();
  }
  if (root.has("faults")) parse_faults(root.child("faults"), sc);
  if (root.has("outputs")) {
    const Node o = root.child("outputs");
    o.only({"candump", "truth_csv"});
    sc.write_candump = o.boolean("candump", true);
    sc.write_truth_csv = o.boolean("truth_csv", true);
  }
  return sc;
}

}  // namespace

// Any yaml-cpp error not foreseen above still names the file.
Scenario parse_scenario(const std::string &text, const std::string &origin) {
  try {
    return parse_document(text, origin);
  } catch (const YAML::Exception &e) {
    throw ScenarioError("scenario " + origin + ": " + e.what());
  }
}

Scenario load_scenario(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError("scenario " + path + ": cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_scenario(s.str(), path);
}

}  // namespace sf::bench
