// footd: configuration validation (each bad file refused with a message naming the key),
// the command line, and the lockstep loop against a scripted bench on real sockets.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <chrono>
#include <iterator>
#include <thread>
#include <vector>

#include "bench_server.h"
#include "sf/frame.h"
#include "sf/host/footd.h"

namespace sf::host {
namespace {

using test::BenchServer;

struct TempDir {
  TempDir() {
    char t[] = "/tmp/sf_footd_test_XXXXXX";
    path = ::mkdtemp(t);
  }
  ~TempDir() { std::system(("rm -rf " + path).c_str()); }
  std::string write(const std::string &name, const std::string &text) const {
    const std::string p = path + "/" + name;
    std::ofstream(p) << text;
    return p;
  }
  std::string path;
};

const char *kValid =
    "links:\n"
    "  bench_dir: run\n"
    "controller:\n"
    "  mode: standard\n"
    "  gamma: 0.5\n"
    "feet:\n"
    "  stale_after_ms: 30\n";

std::string config_error(const std::string &text) {
  TempDir d;
  try {
    load_footd_config(d.write("footd.yaml", text));
  } catch (const FootdConfigError &e) {
    return e.what();
  }
  return "";
}

TEST(FootdConfig, ValidFileAndDefaults) {
  TempDir d;
  const FootdConfig c = load_footd_config(d.write("footd.yaml", kValid));
  EXPECT_EQ(c.foot_bus.type, LinkConfig::Type::kBench);
  EXPECT_EQ(c.foot_bus.socket_path, d.path + "/run/foot_bus.sock");
  EXPECT_EQ(c.robot_bus.socket_path, d.path + "/run/robot_bus.sock");
  EXPECT_EQ(c.wbc.mode, ControllerMode::kStandard);
  EXPECT_EQ(c.wbc.gamma, 0.5);
  EXPECT_EQ(c.wbc.mu, 0.5);
  EXPECT_EQ(c.wbc.lambda_min_n, 5.0);
  EXPECT_FALSE(c.wbc.relax_contact_motion);
  EXPECT_EQ(c.stance_normal_tau_s, 0.1);
  EXPECT_EQ(c.stance_normal_settle_s, 0.1);
  EXPECT_EQ(load_footd_config(d.write("settle.yaml", "links: {bench_dir: r}\ncontroller: {normal_settle_s: 0.05}\n"))
                .stance_normal_settle_s,
            0.05);
  EXPECT_EQ(load_footd_config(d.write("tau.yaml", "links: {bench_dir: r}\ncontroller: {normal_tau_s: 0}\n"))
                .stance_normal_tau_s,
            0.0);
  EXPECT_TRUE(
      load_footd_config(d.write("relaxed.yaml", "links: {bench_dir: r}\ncontroller: {relax_contact_motion: true}\n"))
          .wbc.relax_contact_motion);
  EXPECT_EQ(c.feet.stale_after_us, 30000u);
  EXPECT_EQ(c.clock, LoopClock::kLockstep);
  EXPECT_EQ(c.robot_params_path, default_robot_params_path());
}

TEST(FootdConfig, LocomotionProfileAndLimits) {
  TempDir d;
  const FootdConfig off = load_footd_config(d.write("off.yaml", kValid));
  EXPECT_FALSE(off.locomotion);  // no section: footd only stands
  const FootdConfig c = load_footd_config(
      d.write("footd.yaml", std::string(kValid) + "locomotion:\n"
                                                  "  height_m: 0.44\n"
                                                  "  gait: {period_s: 0.75, duty: 0.62}\n"
                                                  "  limits: {vx_mps: 0.5}\n"
                                                  "  reactive: {late_max_m: 0.25, late_speed_mps: 0.6}\n"
                                                  "  profile:\n"
                                                  "    - {t_s: 3, vx_mps: 0.0}\n"
                                                  "    - {t_s: 5, ramp_s: 2, vx_mps: 0.3, wz_radps: 0.1}\n"
                                                  "    - {t_s: 9, walk: false}\n"
                                                  "command: {udp_port: 0}\n"));
  EXPECT_TRUE(c.locomotion);
  EXPECT_EQ(c.walking.height_m, 0.44);
  EXPECT_EQ(c.walking.height_rate_mps, WalkingSettings{}.height_rate_mps);
  EXPECT_EQ(off.walking.height_m, WalkingSettings{}.height_m);  // not the standing height
  EXPECT_EQ(c.walking.gait.period_s, 0.75);
  EXPECT_EQ(c.walking.gait.duty, 0.62);
  EXPECT_EQ(c.velocity_limits.vx_mps, 0.5);
  EXPECT_EQ(c.walking.late_max_m, 0.25);
  EXPECT_EQ(c.walking.late_speed_mps, 0.6);
  ASSERT_EQ(c.profile.segments().size(), 3u);
  EXPECT_NEAR(c.profile.at(6.0).vx_mps, 0.15, 1e-12);
  EXPECT_TRUE(c.profile.at(6.0).walk);
  EXPECT_FALSE(c.profile.at(9.5).walk);
  EXPECT_EQ(c.command_udp_port, 0);
  EXPECT_NE(config_error(std::string(kValid) + "locomotion:\n  profile:\n    - {t_s: 5}\n    - {t_s: 4}\n")
                .find("'locomotion.profile' segment 1: t_s must be after"),
            std::string::npos);
  EXPECT_NE(config_error(std::string(kValid) + "locomotion:\n  profile:\n    - {t_s: 5, speed: 1}\n")
                .find("'locomotion.profile[0].speed' is not a known key"),
            std::string::npos);
  EXPECT_NE(config_error(std::string(kValid) + "locomotion:\n  profile:\n    - {t_s: 5, walk: maybe}\n")
                .find("'locomotion.profile[0].walk' must be true or false"),
            std::string::npos);
  EXPECT_NE(config_error(std::string(kValid) + "locomotion:\n  reactive: {late_speed_mps: 0}\n")
                .find("'locomotion.reactive.late_speed_mps' must be in [0.05, 2]"),
            std::string::npos);
  EXPECT_NE(config_error(std::string(kValid) + "locomotion:\n  height_m: 0.8\n")
                .find("'locomotion.height_m' must be in [0.25, 0.6]"),
            std::string::npos);
  EXPECT_NE(config_error(std::string(kValid) + "locomotion:\n  gait: {duty: 0.4}\n")
                .find("'locomotion.gait.duty' must be in"),
            std::string::npos);
  EXPECT_NE(
      config_error(std::string(kValid) + "locomotion:\n  profile: 3\n").find("'locomotion.profile' must be a list"),
      std::string::npos);
  EXPECT_NE(config_error(std::string(kValid) + "command: {udp_port: 70000}\n").find("'command.udp_port' must be in"),
            std::string::npos);
}

TEST(FootdConfig, SocketCanLinks) {
  TempDir d;
  const FootdConfig c =
      load_footd_config(d.write("f.yaml",
                                "links:\n  foot_bus: {type: socketcan, interface: can0}\n"
                                "  robot_bus: {type: socketcan, interface: can1}\nloop: {clock: wall}\n"));
  EXPECT_EQ(c.foot_bus.type, LinkConfig::Type::kSocketCan);
  EXPECT_EQ(c.foot_bus.interface, "can0");
  EXPECT_EQ(c.robot_bus.interface, "can1");
  EXPECT_EQ(c.clock, LoopClock::kWall);
}

struct BadCase {
  const char *yaml;
  const char *expect;  // substring of the error
};

TEST(FootdConfig, BadFilesAreRefusedByName) {
  const BadCase cases[] = {
      {"", "empty"},
      {"links: [unclosed\n", "YAML syntax error"},
      {"controler:\n  mode: standard\nlinks: {bench_dir: r}\n", "'controler' is not a known key"},
      {"links: {bench_dir: r}\ncontroller: {mu: abc}\n", "'controller.mu' must be a number"},
      {"links: {bench_dir: r}\ncontroller: {gamma: 1.5}\n", "'controller.gamma' must be in [0, 1]"},
      {"links: {bench_dir: r}\ncontroller: {mode: fancy}\n", "'controller.mode' must be 'standard' or 'terrain_aware'"},
      {"links: {bench_dir: r}\ncontroller: {solver: osqp}\n", "'controller.solver'"},
      {"links: {bench_dir: r}\ncontroller: {torque_limit_nm: 120}\n",
       "'controller.torque_limit_nm' must be in [1, 80]"},
      {"links: {bench_dir: r}\ncontroller: {gains: {com: {kp: -1}}}\n", "'controller.gains.com.kp'"},
      {"links: {bench_dir: r}\ncontroller: {normal_tau_s: -0.1}\n", "'controller.normal_tau_s' must be in [0, 2]"},
      {"links: {bench_dir: r}\ncontroller: {normal_settle_s: 3}\n", "'controller.normal_settle_s' must be in [0, 2]"},
      {"links: {bench_dir: r}\ncontroller: {relax_contact_motion: maybe}\n",
       "'controller.relax_contact_motion' must be true or false"},
      {"controller: {mode: standard}\n", "'links' is required"},
      {"links: {foot_bus: {type: usb}}\n", "'links.foot_bus.type' must be 'bench' or 'socketcan'"},
      {"links: {foot_bus: {type: socketcan}, robot_bus: {type: socketcan, interface: can1}}\n",
       "'links.foot_bus.interface' is required"},
      {"links: {foot_bus: {type: socketcan, interface: can0}}\n", "'links.robot_bus' is required"},
      {"links: {bench_dir: r}\nloop: {clock: fast}\n", "'loop.clock' must be 'lockstep'"},
      {"links: {bench_dir: r}\nloop: {rate_hz: 1000}\n", "'loop.rate_hz' must be in [400, 400]"},
      {"links: {bench_dir: r}\nfeet: {state_rate_hz: 300}\n", "'feet.state_rate_hz' must be one of"},
      {"links: {bench_dir: r}\nfailsafe: {hold_ticks: 2.5}\n", "'failsafe.hold_ticks' must be an integer"},
      {"links: {bench_dir: r}\nstanding: {height: 0.4}\n", "'standing.height' is not a known key"},
      // A key given twice is refused with both lines (yaml-cpp would keep the first silently).
      {"links: {bench_dir: r}\nfeet: {stale_after_ms: 30}\nfeet: {stale_after_ms: 40}\n",
       "footd.yaml:3: 'feet' is given twice (first on line 2)"},
      {"links:\n  bench_dir: r\ncontroller:\n  gamma: 0.5\n  mu: 0.4\n  gamma: 0.7\n",
       "footd.yaml:6: 'controller.gamma' is given twice (first on line 4)"},
  };
  for (const BadCase &c : cases) {
    const std::string err = config_error(c.yaml);
    EXPECT_NE(err.find(c.expect), std::string::npos) << "yaml:\n" << c.yaml << "\nerror: " << err;
    EXPECT_NE(err.find("footd.yaml"), std::string::npos) << "the message names the file: " << err;
  }
  EXPECT_NE(config_error("").find("empty"), std::string::npos);
  try {
    load_footd_config("/nonexistent/footd.yaml");
    FAIL();
  } catch (const FootdConfigError &e) {
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos);
  }
}

// A directory given as the configuration is named as such (it failed with a bare
// "basic_filebuf::underflow error reading the file", no path).
TEST(FootdConfig, DirectoryIsNamed) {
  TempDir d;
  try {
    load_footd_config(d.path);
    FAIL();
  } catch (const FootdConfigError &e) {
    EXPECT_EQ(std::string(e.what()).rfind(d.path + ": is a directory, not a configuration file", 0), 0u) << e.what();
  }
}

int run_footd(const std::string &args, std::string *output) {
  const std::string cmd = std::string(SF_FOOTD_PATH) + " " + args + " 2>&1";
  FILE *p = popen(cmd.c_str(), "r");
  char buf[4096];
  std::string out;
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  if (output) *output = out;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(FootdCli, HelpUsageAndBadConfig) {
  std::string out;
  EXPECT_EQ(run_footd("--help", &out), 0);
  EXPECT_NE(out.find("usage: footd --config FILE"), std::string::npos);
  EXPECT_EQ(run_footd("", &out), 2);
  EXPECT_NE(out.find("--config FILE is required"), std::string::npos);
  EXPECT_EQ(run_footd("--frobnicate", &out), 2);
  TempDir d;
  const std::string bad = d.write("bad.yaml", "links: {bench_dir: r}\ncontroller: {gamma: 2}\n");
  EXPECT_EQ(run_footd("--config " + bad, &out), 2);
  EXPECT_NE(out.find("controller.gamma"), std::string::npos) << out;
  const std::string good = d.write("good.yaml", kValid);
  EXPECT_EQ(run_footd("--config " + good + " --check", &out), 0) << out;
  // Valid file, but no bench listening: a runtime failure naming the socket.
  EXPECT_EQ(run_footd("--config " + good, &out), 1);
  EXPECT_NE(out.find("foot_bus.sock"), std::string::npos) << out;
}

TEST(FootdCli, SigtermStopsCleanlyWhileWaitingForTheBench) {
  TempDir d;
  BenchServer foot_bus(d.path, "foot_bus.sock"), robot_bus(d.path, "robot_bus.sock");
  const std::string cfg = d.write("footd.yaml", "links: {bench_dir: .}\nlog: {file: footd.log}\n");
  const std::string exe = SF_FOOTD_PATH;
  char *argv[] = {const_cast<char *>(exe.c_str()), const_cast<char *>("--config"), const_cast<char *>(cfg.c_str()),
                  nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, environ), 0);
  foot_bus.accept_client();
  robot_bus.accept_client();  // connected: footd now waits for LockstepSync
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  std::ifstream log(d.path + "/footd.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("stopping after 0 ticks"), std::string::npos) << text;
}

// --- the lockstep loop against a scripted bench ------------------------------------------

struct Packer {
  explicit Packer(uint32_t id) : id_(id), info_(sf_msg_find(id)) {}
  Packer &set(const char *name, double v) {
    for (int i = 0; i < info_->signal_count; ++i) {
      if (std::strcmp(info_->signals[i].name, name) == 0) values_[i] = v;
    }
    return *this;
  }
  void send(BenchServer &s, uint8_t counter) {
    uint8_t buf[64];
    const int len = sf_frame_encode(id_, values_, counter, buf, sizeof buf);
    ASSERT_GT(len, 0);
    s.send_frame(id_, buf, static_cast<uint8_t>(len));
  }
  uint32_t id_;
  const sf_msg_info_t *info_;
  double values_[SF_MSG_MAX_SIGNALS] = {};
};

double decoded(const canfd_frame &k, const char *name) {
  const sf_msg_info_t *info = nullptr;
  double v[SF_MSG_MAX_SIGNALS];
  if (sf_frame_decode(nullptr, k.can_id, k.data, k.len, &info, v, nullptr) != SF_FRAME_OK) return std::nan("");
  for (int i = 0; i < info->signal_count; ++i) {
    if (std::strcmp(info->signals[i].name, name) == 0) return v[i];
  }
  return std::nan("");
}

// One tick of a robot standing still: FootState of four loaded feet and JointState at the
// standing configuration q, plus joint_offset_rad(leg, joint) where a test wants a bad reading.
template <class Offset>
void send_standing_feet_and_joints(BenchServer &foot_bus, BenchServer &robot_bus, const RobotModel &model,
                                   const VectorQ &q, int tick, Offset joint_offset_rad) {
  const uint8_t c = static_cast<uint8_t>(tick);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Packer fs(0x021 + static_cast<uint32_t>(leg));
    fs.set("SampleTime_us", tick * 2500).set("SoleQuat_W", 1).set("ShankQuat_W", 1);
    fs.set("Force_Z", 130).set("Contact", 1).set("OrientationValid", 1).set("ShankValid", 1);
    fs.set("WrenchValid", 1).send(foot_bus, c);
    Packer js(0x221 + static_cast<uint32_t>(leg));
    js.set("Tick", tick);
    const char *pos[3] = {"Position_HAA", "Position_HFE", "Position_KFE"};
    for (int j = 0; j < 3; ++j) js.set(pos[j], q(model.joint_v_index(leg, j) + 1) + joint_offset_rad(leg, j));
    js.send(robot_bus, c);
  }
}

// footd against two stand-in bench sockets in a fresh folder, with its log in a temporary file.
struct FootdRig {
  explicit FootdRig(const std::string &yaml)
      : foot_bus(d.path, "foot_bus.sock"),
        robot_bus(d.path, "robot_bus.sock"),
        cfg(load_footd_config(d.write("footd.yaml", yaml))),
        log_file(std::tmpfile()),
        log(log_file),
        footd(cfg, log) {
    foot_bus.accept_client();
    robot_bus.accept_client();
  }
  ~FootdRig() { std::fclose(log_file); }
  bool logged(const char *text) {
    std::rewind(log_file);
    char line[1024];
    while (std::fgets(line, sizeof line, log_file)) {
      if (std::strstr(line, text)) return true;
    }
    return false;
  }
  TempDir d;
  BenchServer foot_bus, robot_bus;
  FootdConfig cfg;
  std::FILE *log_file;
  Logger log;
  Footd footd;
  FootdControl control;
};

TEST(FootdLoop, AnswersEveryLockstepTickWithTorquesAndDone) {
  FootdRig rig("links: {bench_dir: .}\n");
  BenchServer &foot_bus = rig.foot_bus, &robot_bus = rig.robot_bus;
  Footd &footd = rig.footd;
  FootdControl &control = rig.control;
  int rc = -1;
  std::thread loop([&] { rc = footd.run(control); });

  // The robot standing still, as the bench's state estimator would report it.
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  const VectorQ q = model.standing_configuration(0.6, -1.2);
  // 300 ticks = 0.75 s: the settle phase (joint hold, >= 0.5 s with all feet down) hands
  // over to the WBC at 0.5 s.
  const int ticks = 300;
  std::vector<uint32_t> foot_ids;
  double stream_command = 0.0;
  for (int tick = 1; tick <= ticks; ++tick) {
    const uint8_t c = static_cast<uint8_t>(tick);
    send_standing_feet_and_joints(foot_bus, robot_bus, model, q, tick, [](int, int) { return 0.0; });
    Packer pose(0x230);
    pose.set("Tick", tick).set("Position_X", q(0)).set("Position_Y", q(1)).set("Position_Z", q(2));
    pose.set("Quat_W", q(6)).set("Quat_X", q(3)).set("Quat_Y", q(4)).set("Quat_Z", q(5)).send(robot_bus, c);
    Packer(0x231).set("Tick", tick).send(robot_bus, c);
    // The torso IMU of a robot standing level: gravity's reaction along imu_link's z.
    Packer(0x232).set("Tick", tick).set("SpecForce_Z", 9.80665).send(robot_bus, c);
    Packer(0x200).set("Tick", tick).set("SimTime_us", tick * 2500).send(robot_bus, c);
    if (tick == 250) control.mode_request.store(1);  // SIGUSR1: standard controller

    canfd_frame k{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      ASSERT_TRUE(robot_bus.recv_frame(k, 5000)) << "tick " << tick;
      ASSERT_EQ(k.can_id, 0x211u + static_cast<uint32_t>(leg));
      EXPECT_EQ(decoded(k, "Tick"), tick);
      EXPECT_EQ(decoded(k, "Mode"), 0.0) << "torque mode, tick " << tick;
      for (const char *s : {"Torque_HAA", "Torque_HFE", "Torque_KFE"}) {
        EXPECT_LE(std::abs(decoded(k, s)), 80.0);
      }
      if (tick == ticks && leg == 0) {
        EXPECT_GT(std::abs(decoded(k, "Torque_KFE")), 1.0);
      }
    }
    ASSERT_TRUE(robot_bus.recv_frame(k, 5000));
    EXPECT_EQ(k.can_id, 0x201u);
    EXPECT_EQ(decoded(k, "Tick"), tick);
    // Read what the daemon sent on the foot bus (the bench drains its sockets every tick; a
    // full socket would block the daemon).
    canfd_frame ff{};
    while (::recv(foot_bus.conn(), &ff, sizeof ff, MSG_DONTWAIT) == static_cast<ssize_t>(sizeof ff)) {
      foot_ids.push_back(ff.can_id);
      if (ff.can_id == 0x07F) stream_command = decoded(ff, "Command");
    }
  }
  Packer(0x202).set("Tick", ticks).set("Reason", 0).send(robot_bus, 0);  // LockstepEnd: complete
  loop.join();
  robot_bus.close_client();
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(footd.health().ticks, static_cast<uint64_t>(ticks));
  EXPECT_EQ(footd.health().incomplete_state_ticks, 0u);
  EXPECT_EQ(footd.guard().counters().failed_solves, 0u);
  EXPECT_EQ(footd.mode(), ControllerMode::kStandard);
  EXPECT_EQ(footd.health().mode_switches, 1u);
  // The state estimator initialised from the still IMU and ran on: every foot in stance in
  // both contact variants, the estimate against the bench's base state within millimetres.
  const StateEstimation &est = footd.estimation();
  EXPECT_TRUE(est.filter().initialised());
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_EQ(est.contact(ContactVariant::kFootSensor, leg).state, LegContactState::kStance) << leg;
    EXPECT_TRUE(est.filter().contact_active(leg)) << leg;
  }
  ASSERT_TRUE(est.error().known);
  EXPECT_LT(est.error().position_m, 0.005);
  EXPECT_LT(est.error().tilt_rad, 0.01);
  EXPECT_EQ(est.filter().counters().gated, 0u);
  // Settling starts with the first tick (t = 2.5 ms) and lasts 0.5 s.
  EXPECT_NEAR(footd.health().wbc_start_s, 0.5025, 0.0026) << "WBC took over after the settle phase";
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_TRUE(footd.feet().foot(leg).valid);
  // The feet were told to stream first, then got a contact hint every tick and a time sync
  // every 4th.
  ASSERT_FALSE(foot_ids.empty());
  EXPECT_EQ(foot_ids.front(), 0x07Fu);
  EXPECT_EQ(stream_command, 1.0);
  EXPECT_EQ(std::count(foot_ids.begin(), foot_ids.end(), 0x03Fu), ticks);
  EXPECT_EQ(std::count(foot_ids.begin(), foot_ids.end(), 0x01Fu), ticks / 4);
}

TEST(FootdLoop, BadTorsoImuAndEncoderDataAreEventsAndALongImuLossIsTheSafeMode) {
  FootdRig rig("links: {bench_dir: .}\n");
  BenchServer &foot_bus = rig.foot_bus;
  BenchServer &robot_bus = rig.robot_bus;
  int rc = -1;
  std::thread loop([&] { rc = rig.footd.run(rig.control); });
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  const VectorQ q = model.standing_configuration(0.6, -1.2);
  const int ticks = 900;  // after the IMU is back, the attitude reconverges, then 40 good solves
  int damping_ticks = 0;
  for (int tick = 1; tick <= ticks; ++tick) {
    const uint8_t c = static_cast<uint8_t>(tick);
    send_standing_feet_and_joints(foot_bus, robot_bus, model, q, tick, [tick](int leg, int j) {
      return (tick == 260 && leg == 0 && j == 0) ? 0.5 : 0.0;  // one bad reading
    });
    // The torso IMU: a device error at 250, a saturated sample at 251, silent 300..339
    // (100 ms, beyond the 60 ms footd bridges), then back.
    if (tick < 300 || tick >= 340) {
      Packer imu(0x232);
      imu.set("Tick", tick).set("SpecForce_Z", 9.80665);
      if (tick == 250) imu.set("DeviceError", 1);
      if (tick == 251) imu.set("Saturated_Gyro", 1);
      imu.send(robot_bus, c);
    }
    Packer(0x200).set("Tick", tick).set("SimTime_us", tick * 2500).send(robot_bus, c);
    canfd_frame k{};
    for (int leg = 0; leg < kNumLegs; ++leg) {
      ASSERT_TRUE(robot_bus.recv_frame(k, 5000)) << "tick " << tick;
      if (leg == 0 && decoded(k, "Mode") == 1.0) ++damping_ticks;
    }
    ASSERT_TRUE(robot_bus.recv_frame(k, 5000));
    canfd_frame ff{};
    while (::recv(foot_bus.conn(), &ff, sizeof ff, MSG_DONTWAIT) == static_cast<ssize_t>(sizeof ff)) {
    }
  }
  Packer(0x202).set("Tick", ticks).set("Reason", 0).send(robot_bus, 0);
  loop.join();
  robot_bus.close_client();
  EXPECT_EQ(rc, 0);
  const StateEstimation &est = rig.footd.estimation();
  const auto &rejected = est.filter().counters().imu_rejected;
  EXPECT_EQ(rejected[static_cast<size_t>(ImuReject::kDeviceError)], 1u);
  EXPECT_EQ(rejected[static_cast<size_t>(ImuReject::kSaturated)], 1u);
  EXPECT_TRUE(rig.logged("torso IMU: sample rejected (device_error)"));
  EXPECT_TRUE(rig.logged("torso IMU: sample rejected (saturated)"));
  EXPECT_EQ(est.counters().encoder_jumps, 2u);  // into the glitch and back out of it
  EXPECT_TRUE(rig.logged("joint LF_HAA: encoder jump"));
  EXPECT_EQ(est.counters().imu_losses, 1u);
  EXPECT_TRUE(rig.logged("torso IMU lost: no TorsoImu for 25 ticks (limit 24)"));
  EXPECT_TRUE(rig.logged("robot state lost: TorsoImu"));
  EXPECT_TRUE(rig.logged("torso IMU back"));
  EXPECT_EQ(rig.footd.health().state_loss_events, 1u);
  EXPECT_GT(damping_ticks, 0) << "the safe mode damps";
  EXPECT_FALSE(est.imu_lost());
  EXPECT_TRUE(est.base_usable());
  EXPECT_EQ(rig.footd.guard().mode(), CommandMode::kTorque) << "recovered after the IMU came back";
  EXPECT_EQ(est.filter().counters().long_gaps, 1u);  // the 100 ms gap was not integrated
}

TEST(FootdLoop, ABenchThatClosesWithoutLockstepEndIsReportedAsDead) {
  FootdRig rig("links: {bench_dir: .}\n");
  int rc = -1;
  std::thread loop([&] { rc = rig.footd.run(rig.control); });
  rig.robot_bus.close_client();  // killed: no LockstepEnd
  loop.join();
  EXPECT_EQ(rc, 3);
  EXPECT_TRUE(rig.logged("the bench died"));
}

TEST(FootdLoop, WallClockRunsAt400HzAndLeavesTheDrivesDamping) {
  // Hardware mode on the bench sockets: no robot state arrives, so every tick is answered
  // with damping; after run_for_s the daemon stops and sends a last damping command.
  FootdRig rig("links: {bench_dir: .}\nloop: {clock: wall, run_for_s: 0.25}\n");
  BenchServer &robot_bus = rig.robot_bus;
  Footd &footd = rig.footd;
  FootdControl &control = rig.control;
  int frames = 0, damping = 0;
  std::thread reader([&] {
    canfd_frame k{};
    while (robot_bus.recv_frame(k, 500)) {
      ++frames;
      damping += decoded(k, "Mode") == 1.0 ? 1 : 0;
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(footd.run(control), 0);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  reader.join();
  EXPECT_GE(wall_s, 0.24);
  // At most 0.25 s x 400 Hz (+1): never faster than the rate. Fewer only on a machine too
  // loaded to keep up (a late tick is not caught up), so no lower bound beyond "it ran".
  EXPECT_LE(footd.health().ticks, 101u);
  EXPECT_GE(footd.health().ticks, 10u);
  EXPECT_EQ(footd.health().incomplete_state_ticks, footd.health().ticks);
  EXPECT_EQ(frames, damping) << "nothing but damping without a robot state";
  EXPECT_EQ(frames, 4 * static_cast<int>(footd.health().ticks + 1));
}

}  // namespace
}  // namespace sf::host
