#include "outputs.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sf::bench {

using sf::world::kLegNames;
using sf::world::kLegs;

double plank_a_slope_deg(const sf::world::World &w) {
  const auto &t = w.terrain();
  if (t.type == sf::world::TerrainType::variable_pitch) return sf::world::variable_slope_deg(t, w.time_ns() * 1e-9);
  return t.type == sf::world::TerrainType::v_planks ? t.slope_a_deg : 0.0;
}

TruthCsv::TruthCsv(const std::string &path) : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) throw std::runtime_error("cannot write " + path);
  std::fprintf(file_, "t_s,base_x_m,base_y_m,base_z_m,base_qw,base_qx,base_qy,base_qz");
  for (const char *l : kLegNames)
    std::fprintf(file_,
                 ",%s_contact,%s_normal_force_n,%s_nx,%s_ny,%s_nz,%s_px_m,%s_py_m,%s_pz_m,"
                 "%s_sole_qw,%s_sole_qx,%s_sole_qy,%s_sole_qz,%s_fx_n,%s_fy_n,%s_fz_n,"
                 "%s_mx_nm,%s_my_nm,%s_mz_nm,%s_ankle_pitch_deg,%s_ankle_roll_deg,"
                 "%s_slip_mps,%s_sole_tilt_deg",
                 l, l, l, l, l, l, l, l, l, l, l, l, l, l, l, l, l, l, l, l, l, l);
  std::fprintf(file_, ",plank_a_slope_deg,base_vx_mps,base_vy_mps,base_vz_mps");
  // The sole bodies' origins: the estimator's slip truth (tools/sf_analysis/estimation.py).
  for (const char *l : kLegNames) std::fprintf(file_, ",%s_sole_x_m,%s_sole_y_m,%s_sole_z_m", l, l, l);
  std::fprintf(file_, "\n");
}

TruthCsv::~TruthCsv() { std::fclose(file_); }

namespace {
// One CSV row is ~90 numbers, 400 rows per simulated second: std::to_chars prints the same
// correctly rounded digits as printf's %.Nf at a fraction of the cost.
class Row {
 public:
  Row() { line_.reserve(2048); }
  void num(double v, int decimals) {
    // Any double with <= 6 decimals fits (1e308 is 309 digits before the point).
    char digits[400];
    const auto r = std::to_chars(digits, digits + sizeof digits, v, std::chars_format::fixed, decimals);
    separate();
    line_.append(digits, r.ptr);
  }
  void flag(bool v) {
    separate();
    line_.push_back(v ? '1' : '0');
  }
  void write(std::FILE *f) {
    line_.push_back('\n');
    std::fwrite(line_.data(), 1, line_.size(), f);
  }

 private:
  void separate() {
    if (!line_.empty()) line_.push_back(',');
  }
  std::string line_;
};
}  // namespace

void TruthCsv::row(const sf::world::World &w, const std::array<sf::world::FootTruth, kLegs> &feet,
                   const SlipDetector &slip) {
  Row r;
  const auto b = w.base();
  r.num(w.time_ns() * 1e-9, 4);
  for (int i = 0; i < 3; ++i) r.num(b.pos_m[i], 6);
  for (int i = 0; i < 4; ++i) r.num(b.quat[i], 6);
  for (int l = 0; l < kLegs; ++l) {
    const auto &f = feet[static_cast<size_t>(l)];
    r.flag(f.in_contact);
    r.num(f.normal_force_n, 3);
    for (int i = 0; i < 3; ++i) r.num(f.contact_normal[i], 6);
    for (int i = 0; i < 3; ++i) r.num(f.contact_point_m[i], 6);
    for (int i = 0; i < 4; ++i) r.num(f.sole_quat[i], 6);
    for (int i = 0; i < 3; ++i) r.num(f.wrench[i], 3);
    for (int i = 3; i < 6; ++i) r.num(f.wrench[i], 4);
    r.num(f.ankle_pitch_rad * 57.29577951308232, 4);
    r.num(f.ankle_roll_rad * 57.29577951308232, 4);
    r.num(slip.foot(l).speed_mps, 5);
    r.num(slip.foot(l).tilt_deg, 3);
  }
  r.num(plank_a_slope_deg(w), 4);
  for (int i = 0; i < 3; ++i) r.num(b.linvel_world_mps[i], 6);
  for (int l = 0; l < kLegs; ++l)
    for (int i = 0; i < 3; ++i) r.num(feet[static_cast<size_t>(l)].sole_pos_m[i], 6);
  r.write(file_);
}

namespace {

nlohmann::ordered_json bus_json(const sf::bus::SimBus &bus, double sim_s, uint64_t sim_ns) {
  nlohmann::ordered_json j;
  const auto &s = bus.stats();
  j["nominal_bps"] = bus.rates().nominal_bps;
  j["data_bps"] = bus.rates().data_bps;
  j["frames"] = s.frames;
  j["dropped"] = s.dropped;
  j["corrupted"] = s.corrupted;
  j["delayed"] = s.delayed;
  j["bus_off_lost"] = s.bus_off_lost;
  j["load"] = std::round(bus.load(sim_ns) * 1e6) / 1e6;
  j["max_load_100ms"] = std::round(s.max_window_load * 1e6) / 1e6;
  nlohmann::ordered_json ids = nlohmann::ordered_json::object();
  char key[8];
  for (const auto &[id, n] : s.frames_per_id) {
    std::snprintf(key, sizeof key, "0x%03X", id);
    ids[key] = {{"frames", n}, {"rate_hz", std::round(n / sim_s * 1000.0) / 1000.0}};
  }
  j["per_id"] = ids;
  return j;
}

}  // namespace

bool RunStats::foot_degraded(int leg) const {
  const size_t l = static_cast<size_t>(leg);
  const FootStreamStats &f = foot_stream[l];
  return f.max_gap_ns > FootHealth::kMaxGapNs || f.fault_frames > 0 || f.invalid_frames > 0 || foot_mcu_resets[l] > 1 ||
         foot_power_losses[l] > 0 || foot_locked[l];
}

void write_summary(const std::string &path, const Scenario &sc, const sf::world::World &w, const RunStats &st,
                   const sf::bus::SimBus &foot_bus, const sf::bus::SimBus &robot_bus) {
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["scenario_file"] = sc.path;
  j["seed"] = sc.seed;
  j["terrain"] = sf::world::terrain_name(sc.terrain.type);
  j["mode"] = sc.mode == ControllerMode::host ? "host" : "passive";
  j["physics_step_s"] = w.timestep_ns() * 1e-9;
  j["control_rate_hz"] = 400;
  j["ticks"] = st.ticks;
  j["sim_time_s"] = st.sim_time_s;
  j["fell"] = st.fell;
  j["min_base_height_change_m"] = std::round(st.min_base_height_change_m * 1e6) / 1e6;
  j["max_tilt_deg"] = std::round(st.max_tilt_deg * 1e4) / 1e4;
  j["robot_mass_kg"] = std::round(w.total_mass_kg() * 1e4) / 1e4;
  j["emulated_feet"] = st.emulated_feet;
  j["foot_mcu_resets"] = st.foot_resets;
  j["foot_mcu_lockups"] = st.foot_lockups;
  j["robot_bus_bad_frames"] = st.bad_robot_frames;
  j["torque_commands"] = st.torque_commands;
  j["stale_torque_commands"] = st.stale_commands;
  const uint64_t sim_ns = static_cast<uint64_t>(std::llround(st.sim_time_s * 1e9));
  j["buses"] = {{"foot", bus_json(foot_bus, st.sim_time_s, sim_ns)},
                {"robot", bus_json(robot_bus, st.sim_time_s, sim_ns)}};
  nlohmann::ordered_json feet;
  for (int l = 0; l < kLegs; ++l) {
    const auto f = w.foot(l);
    const FootSlip &s = st.slip[static_cast<size_t>(l)];
    auto r = [](double v, double k) { return std::round(v * k) / k; };
    feet[kLegNames[l]] = {{"in_contact", f.in_contact},
                          {"slip_onset_s", s.onset_s},
                          {"slope_at_slip_deg", r(s.slope_at_onset_deg, 1e3)},
                          {"slide_start_s", s.slide_start_s},
                          {"ratio_at_slip", r(s.ratio_at_onset, 1e4)},
                          {"slide_max_m", r(s.slide_max_m, 1e5)},
                          {"slide_path_m", r(s.path_m, 1e5)},
                          {"creep_m", r(s.creep_m, 1e5)},
                          {"sole_not_flat_onset_s", s.not_flat_onset_s},
                          {"slope_at_not_flat_deg", r(s.slope_at_not_flat_deg, 1e3)},
                          {"ankle_at_stop_at_not_flat", s.ankle_at_stop_at_not_flat},
                          {"sole_tilt_max_deg", r(s.tilt_max_deg, 1e3)},
                          {"normal_force_n", std::round(f.normal_force_n * 1000) / 1000},
                          {"contact_normal",
                           {std::round(f.contact_normal[0] * 1e6) / 1e6, std::round(f.contact_normal[1] * 1e6) / 1e6,
                            std::round(f.contact_normal[2] * 1e6) / 1e6}}};
  }
  j["feet_at_end"] = feet;
  j["slip"] = {{"friction", st.friction},
               {"anchor_s", SlipDetector::kAnchorS},
               {"slip_m", SlipDetector::kSlipM},
               {"not_flat_deg", SlipDetector::kNotFlatDeg},
               {"creep_below_friction_fraction", SlipDetector::kCreepFraction}};
  auto socket_json = [](const RunStats::SocketStats &k) {
    return nlohmann::ordered_json{{"rejected", k.rejected}, {"overflow", k.overflow}, {"foreign", k.foreign}};
  };
  j["sockets"] = {{"foot", socket_json(st.foot_socket)}, {"robot", socket_json(st.robot_socket)}};
  j["foot_faults_applied"] = st.foot_faults_applied;
  nlohmann::ordered_json health = nlohmann::ordered_json::object();
  nlohmann::ordered_json slipped = nlohmann::ordered_json::array(), degraded = nlohmann::ordered_json::array();
  nlohmann::ordered_json not_flat = nlohmann::ordered_json::array();
  for (int l = 0; l < kLegs; ++l) {
    if (st.slip[static_cast<size_t>(l)].onset_s >= 0.0) slipped.push_back(kLegNames[l]);
    if (st.slip[static_cast<size_t>(l)].not_flat_onset_s >= 0.0) not_flat.push_back(kLegNames[l]);
    if (st.emulated_feet == 0) continue;
    const FootStreamStats &f = st.foot_stream[static_cast<size_t>(l)];
    health[kLegNames[l]] = {{"state_frames", f.state_frames},
                            {"max_gap_ms", std::round(f.max_gap_ns * 1e-3) / 1e3},
                            {"fault_frames", f.fault_frames},
                            {"invalid_frames", f.invalid_frames},
                            {"mcu_resets", st.foot_mcu_resets[static_cast<size_t>(l)]},
                            {"power_losses", st.foot_power_losses[static_cast<size_t>(l)]},
                            {"locked_up", st.foot_locked[static_cast<size_t>(l)]},
                            {"degraded", st.foot_degraded(l)}};
    if (st.foot_degraded(l)) degraded.push_back(kLegNames[l]);
  }
  if (st.emulated_feet > 0) j["feet_health"] = health;
  j["verdict"] = {
      {"stood", !st.fell}, {"slipped_feet", slipped}, {"not_flat_feet", not_flat}, {"degraded_feet", degraded}};
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << j.dump(2) << "\n";
}

}  // namespace sf::bench
