#include "sf/host/footd_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <vector>

namespace sf::host {
namespace {

// Reads one YAML mapping, remembering which keys were used so unknown ones (typos) can be
// refused by name.
class Section {
 public:
  Section(const YAML::Node &node, std::string where, const std::string &file)
      : node_(node), where_(std::move(where)), file_(file) {
    // Absent and empty ("key:" with nothing after it) sections both mean "all defaults".
    if (node_ && !node_.IsNull() && !node_.IsMap()) {
      fail(where_.empty() ? "the file" : where_, "must be a mapping");
    }
    reject_duplicates();
  }
  [[noreturn]] void fail(const std::string &key, const std::string &what) const {
    throw FootdConfigError(file_ + ": '" + key + "' " + what);
  }
  std::string path(const std::string &key) const { return where_.empty() ? key : where_ + "." + key; }
  bool has(const std::string &key) {
    used_.insert(key);
    return present() && get(key);
  }
  Section section(const std::string &key) {
    used_.insert(key);
    return Section(present() ? get(key) : YAML::Node(), path(key), file_);
  }
  std::string str(const std::string &key, const std::string &def, bool required = false) {
    if (!has(key)) {
      if (required) fail(path(key), "is required");
      return def;
    }
    const YAML::Node n = get(key);
    if (!n.IsScalar()) fail(path(key), "must be a string");
    return n.as<std::string>();
  }
  double num(const std::string &key, double def, double lo, double hi) {
    if (!has(key)) return def;
    double v = 0.0;
    try {
      v = get(key).as<double>();
    } catch (const YAML::Exception &) {
      fail(path(key), "must be a number, got '" + scalar(get(key)) + "'");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(path(key), "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
    }
    return v;
  }
  bool boolean(const std::string &key, bool def) {
    if (!has(key)) return def;
    try {
      return get(key).as<bool>();
    } catch (const YAML::Exception &) {
      fail(path(key), "must be true or false, got '" + scalar(get(key)) + "'");
    }
  }
  // The mappings of a sequence `key` (each named key[i] in errors).
  std::vector<Section> list(const std::string &key) {
    std::vector<Section> out;
    if (!has(key)) return out;
    const YAML::Node n = get(key);
    if (!n.IsSequence()) fail(path(key), "must be a list");
    for (size_t i = 0; i < n.size(); ++i) out.emplace_back(n[i], path(key) + "[" + std::to_string(i) + "]", file_);
    return out;
  }
  int integer(const std::string &key, int def, int lo, int hi) {
    const double v = num(key, def, lo, hi);
    if (v != std::floor(v)) fail(path(key), "must be an integer, got " + fmt(v));
    return static_cast<int>(v);
  }
  // YAML maps have unique keys, but yaml-cpp keeps both and lookups see the first: a key
  // given twice would silently drop one value.
  void reject_duplicates() const {
    if (!present()) return;
    std::map<std::string, int> first_line;
    for (const auto &kv : node_) {
      if (!kv.first.IsScalar()) continue;
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = first_line.emplace(kv.first.Scalar(), line);
      if (!fresh) {
        throw FootdConfigError(file_ + ":" + std::to_string(line) + ": '" + path(it->first) +
                               "' is given twice (first on line " + std::to_string(it->second) + ")");
      }
    }
  }
  void reject_unknown() const {
    if (!present()) return;
    for (const auto &kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_.count(k)) fail(path(k), "is not a known key");
    }
  }

 private:
  bool present() const { return node_ && node_.IsMap(); }
  // Const lookup: yaml-cpp's non-const operator[] would insert the key.
  YAML::Node get(const std::string &key) const {
    const YAML::Node &n = node_;
    return n[key];
  }
  static std::string scalar(const YAML::Node &n) { return n.IsScalar() ? n.as<std::string>() : "<not a scalar>"; }
  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }
  YAML::Node node_;
  std::string where_;
  const std::string &file_;
  std::set<std::string> used_;
};

std::string resolve(const std::string &base_dir, const std::string &p) {
  if (p.empty() || p[0] == '/') return p;
  return base_dir + "/" + p;
}

LinkConfig parse_link(Section s, const std::string &base_dir, const std::string &default_socket) {
  LinkConfig l;
  const std::string type = s.str("type", "", true);
  if (type == "bench") {
    l.type = LinkConfig::Type::kBench;
    l.socket_path = resolve(base_dir, s.str("socket", default_socket, default_socket.empty()));
  } else if (type == "socketcan") {
    l.type = LinkConfig::Type::kSocketCan;
    l.interface = s.str("interface", "", true);
  } else {
    s.fail(s.path("type"), "must be 'bench' or 'socketcan', got '" + type + "'");
  }
  s.reject_unknown();
  return l;
}

PdGains parse_gains(Section s, PdGains def) {
  PdGains g{s.num("kp", def.kp, 0.0, 1e5), s.num("kd", def.kd, 0.0, 1e4)};
  s.reject_unknown();
  return g;
}

void parse_locomotion(Section loco, FootdConfig &c) {
  WalkingSettings &w = c.walking;
  w.height_m = loco.num("height_m", w.height_m, 0.25, 0.6);
  w.height_rate_mps = loco.num("height_rate_mps", w.height_rate_mps, 0.005, 0.5);
  Section gait = loco.section("gait");
  w.gait.period_s = gait.num("period_s", w.gait.period_s, 0.3, 2.0);
  w.gait.duty = gait.num("duty", w.gait.duty, 0.51, 0.9);
  gait.reject_unknown();
  Section sw = loco.section("swing");
  w.swing.apex_m = sw.num("apex_m", w.swing.apex_m, 0.02, 0.3);
  w.swing.liftoff_speed_mps = sw.num("liftoff_speed_mps", w.swing.liftoff_speed_mps, 0.0, 2.0);
  w.swing.touchdown_speed_mps = sw.num("touchdown_speed_mps", w.swing.touchdown_speed_mps, 0.0, 2.0);
  w.swing.joint_speed_fraction = sw.num("joint_speed_fraction", w.swing.joint_speed_fraction, 0.1, 1.0);
  w.swing.min_apex_m = sw.num("min_apex_m", w.swing.min_apex_m, 0.01, w.swing.apex_m);
  sw.reject_unknown();
  Section fh = loco.section("footholds");
  w.foothold.feedback_max_m = fh.num("feedback_max_m", w.foothold.feedback_max_m, 0.0, 0.5);
  w.foothold.reach_max_m = fh.num("reach_max_m", w.foothold.reach_max_m, 0.0, 0.5);
  fh.reject_unknown();
  Section st = loco.section("start");
  w.centre_tolerance_m = st.num("centre_tolerance_m", w.centre_tolerance_m, 0.001, 0.2);
  w.centre_timeout_s = st.num("centre_timeout_s", w.centre_timeout_s, 0.0, 10.0);
  st.reject_unknown();
  Section att = loco.section("attitude");
  w.attitude_tau_s = att.num("tau_s", w.attitude_tau_s, 0.01, 10.0);
  w.max_tilt_rad = att.num("max_tilt_rad", w.max_tilt_rad, 0.0, 0.6);
  att.reject_unknown();
  Section re = loco.section("reactive");
  w.late_max_m = re.num("late_max_m", w.late_max_m, 0.0, 0.3);
  w.late_speed_mps = re.num("late_speed_mps", w.late_speed_mps, 0.05, 2.0);
  w.contact_lost_s = re.num("contact_lost_s", w.contact_lost_s, 0.0, 1.0);
  w.contact_lost_min_n = re.num("contact_lost_min_n", w.contact_lost_min_n, 0.0, 1000.0);
  w.stumble_lag_m = re.num("stumble_lag_m", w.stumble_lag_m, 0.0, 0.5);
  w.stumble_raise_m = re.num("stumble_raise_m", w.stumble_raise_m, 0.0, 0.2);
  w.stumble_max_retries = re.integer("stumble_max_retries", w.stumble_max_retries, 0, 5);
  w.slip_probability = re.num("slip_probability", w.slip_probability, 0.01, 0.99);
  w.slip_confirm_s = re.num("slip_confirm_s", w.slip_confirm_s, 0.0, 1.0);
  w.contact_damping_per_s = re.num("contact_damping_per_s", w.contact_damping_per_s, 0.0, 400.0);
  w.slip_damping_per_s = re.num("slip_damping_per_s", w.slip_damping_per_s, 0.0, 400.0);
  re.reject_unknown();
  Section lim = loco.section("limits");
  VelocityLimits &l = c.velocity_limits;
  l.vx_mps = lim.num("vx_mps", l.vx_mps, 0.0, 2.0);
  l.vy_mps = lim.num("vy_mps", l.vy_mps, 0.0, 1.0);
  l.wz_radps = lim.num("wz_radps", l.wz_radps, 0.0, 2.0);
  l.lin_acc_mps2 = lim.num("lin_acc_mps2", l.lin_acc_mps2, 0.01, 10.0);
  l.yaw_acc_radps2 = lim.num("yaw_acc_radps2", l.yaw_acc_radps2, 0.01, 20.0);
  lim.reject_unknown();
  std::vector<VelocitySegment> segments;
  for (Section &s : loco.list("profile")) {
    VelocitySegment v;
    v.t_s = s.num("t_s", 0.0, 0.0, 1e7);
    v.ramp_s = s.num("ramp_s", 0.0, 0.0, 600.0);
    v.target.vx_mps = s.num("vx_mps", 0.0, -10.0, 10.0);  // clamped to the limits when used
    v.target.vy_mps = s.num("vy_mps", 0.0, -10.0, 10.0);
    v.target.wz_radps = s.num("wz_radps", 0.0, -10.0, 10.0);
    v.target.walk = s.boolean("walk", true);
    s.reject_unknown();
    segments.push_back(v);
  }
  try {
    c.profile = VelocityProfile(std::move(segments));
  } catch (const std::invalid_argument &e) {
    loco.fail(loco.path("profile"), e.what());
  }
  loco.reject_unknown();
}

}  // namespace

FootdConfig load_footd_config(const std::string &file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw FootdConfigError(file +
                           ": is a directory, not a configuration file (give the YAML file, "
                           "e.g. host/config/footd.bench.yaml)");
  }
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.is_open() || in.bad()) throw FootdConfigError(file + ": cannot read the configuration file");
  return parse_footd_config(text, file);
}

FootdConfig parse_footd_config(const std::string &yaml_text, const std::string &file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception &e) {
    throw FootdConfigError(file + ": YAML syntax error: " + e.what());
  }
  if (!root || root.IsNull()) throw FootdConfigError(file + ": the configuration file is empty");
  const std::string base_dir = file.find('/') == std::string::npos ? "." : file.substr(0, file.rfind('/'));
  FootdConfig c;
  c.source = file;
  try {
    Section top(root, "", file);
    c.robot_params_path = resolve(base_dir, top.str("robot_params", default_robot_params_path()));
    c.share_dir = resolve(base_dir, top.str("share_dir", default_share_dir()));

    Section links = top.section("links");
    if (!top.has("links")) top.fail("links", "is required (foot_bus and robot_bus, or bench_dir)");
    const std::string bench_dir = resolve(base_dir, links.str("bench_dir", ""));
    const std::string dflt_foot = bench_dir.empty() ? "" : bench_dir + "/foot_bus.sock";
    const std::string dflt_robot = bench_dir.empty() ? "" : bench_dir + "/robot_bus.sock";
    if (links.has("foot_bus")) {
      c.foot_bus = parse_link(links.section("foot_bus"), base_dir, dflt_foot);
    } else if (!bench_dir.empty()) {
      c.foot_bus.socket_path = dflt_foot;
    } else {
      links.fail("links.foot_bus", "is required (or give links.bench_dir)");
    }
    if (links.has("robot_bus")) {
      c.robot_bus = parse_link(links.section("robot_bus"), base_dir, dflt_robot);
    } else if (!bench_dir.empty()) {
      c.robot_bus.socket_path = dflt_robot;
    } else {
      links.fail("links.robot_bus", "is required (or give links.bench_dir)");
    }
    links.reject_unknown();

    Section loop = top.section("loop");
    const std::string clock = loop.str("clock", "lockstep");
    if (clock == "lockstep") {
      c.clock = LoopClock::kLockstep;
    } else if (clock == "wall") {
      c.clock = LoopClock::kWall;
    } else {
      loop.fail("loop.clock", "must be 'lockstep' (bench) or 'wall' (hardware), got '" + clock + "'");
    }
    c.rate_hz = loop.num("rate_hz", 400.0, 400.0, 400.0);  // the protocol's control rate
    // 0: wait for the bench for ever (a foot halted in GDB stops the bench's clock).
    c.sync_timeout_s = loop.num("sync_timeout_s", 10.0, 0.0, 3600.0);
    c.run_for_s = loop.num("run_for_s", 0.0, 0.0, 1e7);
    loop.reject_unknown();

    Section ctl = top.section("controller");
    const std::string mode = ctl.str("mode", "terrain_aware");
    if (!parse_controller_mode(mode, c.wbc.mode)) {
      ctl.fail("controller.mode", "must be 'standard' or 'terrain_aware', got '" + mode + "'");
    }
    const std::string solver = ctl.str("solver", "eiquadprog");
    if (!parse_qp_solver(solver, c.wbc.solver)) {
      ctl.fail("controller.solver", "must be 'eiquadprog' or 'proxsuite', got '" + solver + "'");
    }
    c.wbc.gamma = ctl.num("gamma", 0.25, 0.0, 1.0);
    c.wbc.mu = ctl.num("mu", 0.5, 0.01, 2.0);
    c.wbc.lambda_min_n = ctl.num("lambda_min_n", 5.0, 0.0, 200.0);
    c.wbc.torque_limit_nm = ctl.num("torque_limit_nm", 80.0, 1.0, 80.0);
    Section gains = ctl.section("gains");
    c.wbc.com = parse_gains(gains.section("com"), c.wbc.com);
    c.wbc.base_angular = parse_gains(gains.section("base_angular"), c.wbc.base_angular);
    c.wbc.swing = parse_gains(gains.section("swing"), c.wbc.swing);
    c.wbc.swing_weight = ctl.num("swing_weight", c.wbc.swing_weight, 0.01, 1.0);
    c.wbc.relax_contact_motion = ctl.boolean("relax_contact_motion", c.wbc.relax_contact_motion);
    c.stance_normal_tau_s = ctl.num("normal_tau_s", c.stance_normal_tau_s, 0.0, 2.0);
    c.stance_normal_settle_s = ctl.num("normal_settle_s", c.stance_normal_settle_s, 0.0, 2.0);
    gains.reject_unknown();
    ctl.reject_unknown();

    Section st = top.section("standing");
    c.standing.height_m = st.num("height_m", c.standing.height_m, 0.2, 0.7);
    c.standing.stand_up_duration_s = st.num("stand_up_s", c.standing.stand_up_duration_s, 0.1, 60.0);
    c.standing.settle_kp_nm_per_rad = st.num("settle_kp_nm_per_rad", c.standing.settle_kp_nm_per_rad, 0.0, 2000.0);
    c.standing.settle_kd_nms_per_rad = st.num("settle_kd_nms_per_rad", c.standing.settle_kd_nms_per_rad, 0.0, 100.0);
    c.standing.settle_min_s = st.num("settle_min_s", c.standing.settle_min_s, 0.0, 60.0);
    c.standing.settle_max_s = st.num("settle_max_s", c.standing.settle_max_s, 0.0, 600.0);
    if (c.standing.settle_max_s < c.standing.settle_min_s) {
      st.fail("standing.settle_max_s", "must not be below standing.settle_min_s");
    }
    st.reject_unknown();

    c.locomotion = top.has("locomotion");
    parse_locomotion(top.section("locomotion"), c);
    Section cmd = top.section("command");
    c.command_udp_port = cmd.integer("udp_port", 0, 0, 65535);
    cmd.reject_unknown();
    if (c.command_udp_port != 0) c.locomotion = true;  // live commands drive the walking controller

    Section feet = top.section("feet");
    c.feet_state_rate_hz = feet.integer("state_rate_hz", 400, 50, 400);
    if (c.feet_state_rate_hz != 400 && c.feet_state_rate_hz != 200 && c.feet_state_rate_hz != 100 &&
        c.feet_state_rate_hz != 50) {
      feet.fail("feet.state_rate_hz", "must be one of 400, 200, 100, 50");
    }
    // Default: three missed frames at that rate (8 ms at 400 Hz; frames come 2 or 3 ms apart).
    const double period_ms = 1000.0 / c.feet_state_rate_hz;
    c.feet.stale_after_us =
        static_cast<uint64_t>(1000.0 * feet.num("stale_after_ms", 3.2 * period_ms, 1.5 * period_ms, 1000.0));
    feet.reject_unknown();

    Section fs = top.section("failsafe");
    c.guard.hold_ticks = fs.integer("hold_ticks", 10, 0, 400);
    c.guard.recover_ticks = fs.integer("recover_ticks", 40, 1, 4000);
    c.joint_state_max_age_ticks =
        static_cast<uint32_t>(std::lround(fs.num("joint_state_max_age_ms", 20.0, 0.0, 1000.0) * c.rate_hz / 1000.0));
    c.base_state_max_age_ticks =
        static_cast<uint32_t>(std::lround(fs.num("base_state_max_age_ms", 60.0, 0.0, 1000.0) * c.rate_hz / 1000.0));
    c.estimation.imu_max_age_ticks =
        static_cast<uint32_t>(std::lround(fs.num("torso_imu_max_age_ms", 60.0, 0.0, 1000.0) * c.rate_hz / 1000.0));
    fs.reject_unknown();

    Section est = top.section("estimation");
    const std::string source = est.str("base_source", "estimate");
    if (source == "estimate") {
      c.estimation.source = BaseSource::kEstimate;
    } else if (source == "bus") {
      c.estimation.source = BaseSource::kBus;
    } else {
      est.fail("estimation.base_source",
               "must be 'estimate' (the robot's own sensors) or 'bus' "
               "(the bench's diagnostic BaseStatePose/Twist), got '" +
                   source + "'");
    }
    const std::string variant = est.str("contact_variant", "foot_sensor");
    if (variant == "foot_sensor") {
      c.estimation.variant = ContactVariant::kFootSensor;
    } else if (variant == "kinematics_only") {
      c.estimation.variant = ContactVariant::kKinematicsOnly;
    } else {
      est.fail("estimation.contact_variant", "must be 'foot_sensor' or 'kinematics_only', got '" + variant + "'");
    }
    c.estimation.imu_frame = est.str("imu_frame", c.estimation.imu_frame);
    c.estimation.encoder_jump_rad = est.num("encoder_jump_rad", c.estimation.encoder_jump_rad, 0.001, 10.0);
    c.estimation.filter.kinematics_noise_m =
        est.num("kinematics_noise_m", c.estimation.filter.kinematics_noise_m, 1e-5, 0.1);
    c.estimation.filter.chi2_gate = est.num("chi2_gate", c.estimation.filter.chi2_gate, 1.0, 1e6);
    est.reject_unknown();

    Section log = top.section("log");
    c.log_file = resolve(base_dir, log.str("file", ""));
    // On the bench the command log goes into the run folder unless set (or set to "").
    const std::string command_log = log.str("command_file", bench_dir.empty() ? "" : bench_dir + "/host_commands.csv");
    c.command_log_file = command_log.empty() ? "" : resolve(base_dir, command_log);
    const std::string estimate_log =
        log.str("estimate_file", bench_dir.empty() ? "" : bench_dir + "/host_estimate.csv");
    c.estimate_log_file = estimate_log.empty() ? "" : resolve(base_dir, estimate_log);
    c.health_period_s = log.num("health_period_s", 1.0, 0.01, 3600.0);
    log.reject_unknown();
    top.reject_unknown();
  } catch (const YAML::Exception &e) {
    throw FootdConfigError(file + ": " + e.what());
  }
  return c;
}

}  // namespace sf::host
