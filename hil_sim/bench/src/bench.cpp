#include "bench.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include "feet.hpp"
#include "outputs.hpp"
#include "robot_node.hpp"
#include "slip.hpp"
#include "sf/bus/candump.hpp"
#include "sf/bus/socket_port.hpp"
#include "sf/world/pd_hold.hpp"

namespace sf::bench {
namespace {

double tilt_deg(const sf::world::Quat &q) {
  const double zz = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  return std::acos(std::max(-1.0, std::min(1.0, zz))) * 57.29577951308232;
}

// What a foot's sensors experience, from MuJoCo's truth of that foot.
sf::emu::SensorTruth to_sensor_truth(const sf::world::FootTruth &t) {
  sf::emu::SensorTruth s;
  s.sole.specific_force_mps2 = t.sole_specific_force_mps2;
  s.sole.angular_rate_radps = t.sole_angular_rate_radps;
  s.shank.specific_force_mps2 = t.shank_specific_force_mps2;
  s.shank.angular_rate_radps = t.shank_angular_rate_radps;
  s.wrench = t.wrench;  // same convention: at the ankle centre, in F, Fz > 0 when loaded
  return s;
}

// Runs the bus until everything queued has been delivered; returns the bus time then.
uint64_t drain(sf::bus::SimBus &bus, uint64_t from_ns) {
  uint64_t t = from_ns;
  while (!bus.idle()) {
    t += 50'000;  // 50 us steps: shorter than any frame, so no frame is skipped over
    bus.advance_to(t);
  }
  return t;
}

}  // namespace

unsigned default_feet_threads() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1u : std::min(cores, static_cast<unsigned>(sf::world::kLegs));
}

RunResult run_bench(const Scenario &sc, const RunOptions &opt) {
  namespace fs = std::filesystem;
  fs::create_directories(opt.out_dir);
  const bool host_mode = sc.mode == ControllerMode::host && !opt.force_passive;

  sf::world::World world(opt.model_path, sc.terrain, sc.start);
  sf::bus::SimBus foot_bus("foot_bus", sf::bus::BitRates{}, sc.seed * 2 + 1);
  sf::bus::SimBus robot_bus("robot_bus", sf::bus::BitRates{}, sc.seed * 2 + 2);
  for (const BusFault &f : sc.faults) (f.bus == "foot" ? foot_bus : robot_bus).add_fault(f.fault);
  for (uint32_t id : {kLockstepSyncId, kLockstepDoneId, kLockstepEndId}) robot_bus.exempt_from_faults(id);
  std::optional<sf::bus::CandumpWriter> foot_log, robot_log;
  if (sc.write_candump) {
    foot_log.emplace((fs::path(opt.out_dir) / "foot_bus.log").string(), "foot_bus");
    robot_log.emplace((fs::path(opt.out_dir) / "robot_bus.log").string(), "robot_bus");
    foot_bus.set_tap([&](const sf::bus::Frame &f) { foot_log->write(f); });
    robot_bus.set_tap([&](const sf::bus::Frame &f) { robot_log->write(f); });
  }
  RobotNode robot(robot_bus, sc.base_noise, sc.base_state, sc.seed);
  TorsoImu torso_imu(world, sc.seed);
  JointEncoders encoders(world, sc.seed);
  std::unique_ptr<Feet> feet;
  const std::string feet_dir = !opt.feet_dir.empty() ? opt.feet_dir : sc.feet_dir;
  if (!feet_dir.empty()) {
    feet = std::make_unique<Feet>(foot_bus, feet_dir, sc.seed, opt.feet_threads);
    feet->schedule(sc.foot_faults);
  } else if (!sc.foot_faults.empty()) {
    throw BenchError("the scenario has foot faults but no feet (give feet.images or --feet)");
  }
  if (!opt.gdb.empty() && !feet) throw BenchError("--gdb: this scenario has no emulated feet (feet.images or --feet)");
  for (const sf::emu::GdbEndpoint &e : opt.gdb) {
    if (e.node == 0) throw BenchError("--gdb: name the foot, e.g. LF=3333");
    feet->serve_gdb(e);
  }
  sf::bus::SocketPort foot_socket(foot_bus, (fs::path(opt.out_dir) / "foot_bus.sock").string());
  sf::bus::SocketPort robot_socket(robot_bus, (fs::path(opt.out_dir) / "robot_bus.sock").string());
  std::optional<TruthCsv> truth;
  if (sc.write_truth_csv) truth.emplace((fs::path(opt.out_dir) / "truth.csv").string());

  const int timeout_ms = static_cast<int>(sc.host_timeout_s * 1000.0);
  if (host_mode) {
    robot_socket.accept_one_sender();
    if (!opt.quiet) std::fprintf(stderr, "hil_sim: waiting for the host on %s\n", robot_socket.path().c_str());
    if (!robot_socket.wait_for_client(timeout_ms))
      throw BenchError("no host connected to " + robot_socket.path() + " within " + std::to_string(sc.host_timeout_s) +
                       " s");
  }

  const uint64_t steps_per_tick = kTickNs / world.timestep_ns();
  const uint64_t ticks = static_cast<uint64_t>(std::llround(sc.duration_s * 1e9 / kTickNs));
  const double z0 = world.base().pos_m[2];
  RunStats st;
  sf::world::JointArray torque{};
  SlipDetector slip(sc.terrain.friction);
  std::array<sf::world::FootTruth, sf::world::kLegs> feet_truth{};
  const auto wall0 = std::chrono::steady_clock::now();
  for (uint64_t k = 0; k < ticks; ++k) {
    const uint64_t t = world.time_ns();
    const uint32_t tick = static_cast<uint32_t>(k);
    // Robot bus: state of this tick, then the sync frame once the state is on the wire.
    robot.publish_state(tick, t, encoders.read(world.joints()), torso_imu.output(world, kTickNs * 1e-9), world.base());
    const uint64_t state_done = drain(robot_bus, t);
    robot.publish_sync(tick, state_done);
    const uint64_t sync_done = drain(robot_bus, state_done);
    robot_socket.forward();
    if (host_mode) {
      // The host answers JointTorqueCmd x4, then LockstepDone(tick); its frames go on the
      // bus at the bench's time, in arrival order.
      const bool done = robot_socket.wait_for(sync_done, timeout_ms,
                                              [&](const sf::bus::Frame &f) { return f.id == kLockstepDoneId; });
      drain(robot_bus, sync_done);
      robot.receive();
      if (!done || !robot.done_received(tick))
        throw BenchError("lockstep: no LockstepDone for tick " + std::to_string(tick) + " from the host within " +
                         std::to_string(sc.host_timeout_s) + " s (wall clock); the run is void");
      robot_socket.forward();
      // What the host put on the foot bus during its tick (contact hints, time sync,
      // commands) is in the socket now, since it was sent before LockstepDone: take it at
      // this tick boundary, whatever the wall-clock timing of the two processes.
      foot_socket.poll(sync_done);
    } else {
      robot_socket.poll(sync_done);  // tools may listen and talk; nothing waits for them
      drain(robot_bus, sync_done);
      robot.receive();
      robot_socket.forward();
    }
    // One physics step; returns its start time.
    auto step_physics = [&] {
      const uint64_t now = world.time_ns();
      const sf::world::JointTruth joints = world.joints();
      if (host_mode) {
        robot.apply_due(now, joints, sc.gains.kd_nms_per_rad, torque);
      } else {
        torque = sf::world::pd_hold_torques(sc.gains, sc.start.joints_rad, joints);
      }
      world.set_joint_torques(torque);
      world.step();
      torso_imu.sample(world);
      encoders.sample(world);
      return now;
    };
    // Within a tick the physics uses nothing from the foot bus (torques change at tick
    // boundaries), so step s + 1 runs while the feet emulate step s with its truth, which
    // they were handed before; the bus and the sockets see every step in the same order as
    // without the overlap, and the tick ends with physics, feet and bus all at its end.
    uint64_t step_start = step_physics();
    for (uint64_t s = 0; s < steps_per_tick; ++s) {
      const uint64_t step_end = world.time_ns();
      if (!host_mode) foot_socket.poll(step_start);  // tools talking to a passive bench
      if (feet) feet->begin(step_end, [&world](int leg) { return to_sensor_truth(world.foot(leg)); });
      if (s + 1 < steps_per_tick) step_start = step_physics();
      if (feet) feet->finish();
      foot_bus.advance_to(step_end);
      if (feet) feet->deliver();
      foot_socket.forward();
    }
    robot_bus.advance_to(world.time_ns());
    const double slope_deg = plank_a_slope_deg(world);
    for (int l = 0; l < sf::world::kLegs; ++l) {
      feet_truth[static_cast<size_t>(l)] = world.foot(l);
      slip.update(world.time_ns() * 1e-9, kTickNs * 1e-9, l, sole_sample(world, feet_truth[static_cast<size_t>(l)]),
                  slope_deg);
    }
    if (truth) truth->row(world, feet_truth, slip);
    const auto base = world.base();
    st.min_base_height_change_m = std::min(st.min_base_height_change_m, base.pos_m[2] - z0);
    st.max_tilt_deg = std::max(st.max_tilt_deg, tilt_deg(base.quat));
    if (opt.realtime) {
      std::this_thread::sleep_until(wall0 + std::chrono::nanoseconds(world.time_ns()));
    }
  }
  // Tell the host the run is complete, so that it can tell this end from a bench that died.
  robot.publish_end(ticks == 0 ? 0 : static_cast<uint32_t>(ticks - 1), true, world.time_ns());
  drain(robot_bus, world.time_ns());
  robot_socket.forward();
  st.ticks = ticks;
  st.friction = slip.friction();
  for (int l = 0; l < sf::world::kLegs; ++l) st.slip[static_cast<size_t>(l)] = slip.foot(l);
  st.sim_time_s = world.time_ns() * 1e-9;
  // fell: the base dropped by a third of its standing height or tipped past 45 deg
  st.fell = st.min_base_height_change_m < -0.2 || st.max_tilt_deg > 45.0;
  st.bad_robot_frames = robot.bad_frames();
  st.torque_commands = robot.commands();
  st.stale_commands = robot.stale_commands();
  st.emulated_feet = feet ? sf::world::kLegs : 0;
  if (feet) {
    for (int l = 0; l < sf::world::kLegs; ++l) {
      const size_t i = static_cast<size_t>(l);
      const sf::emu::Counters &c = feet->mcu(l).counters();
      st.foot_resets += c.resets;
      st.foot_lockups += feet->mcu(l).lockup().locked ? 1 : 0;
      st.foot_mcu_resets[i] = c.resets;
      st.foot_power_losses[i] = c.power_losses;
      st.foot_locked[i] = feet->mcu(l).lockup().locked;
      st.foot_stream[i] = feet->health().leg(l);
    }
    st.foot_faults_applied = feet->faults_applied();
  }
  st.foot_socket = {foot_socket.rejected_frames(), foot_socket.overflow_frames(), foot_socket.foreign_frames()};
  st.robot_socket = {robot_socket.rejected_frames(), robot_socket.overflow_frames(), robot_socket.foreign_frames()};
  write_summary((fs::path(opt.out_dir) / "summary.json").string(), sc, world, st, foot_bus, robot_bus);
  RunResult r;
  r.fell = st.fell;
  for (int l = 0; l < sf::world::kLegs; ++l) {
    const FootSlip &fs = st.slip[static_cast<size_t>(l)];
    if (fs.onset_s >= 0.0) r.slipped_feet += std::string(r.slipped_feet.empty() ? "" : " ") + sf::world::kLegNames[l];
    if (fs.not_flat_onset_s >= 0.0)
      r.not_flat_feet += std::string(r.not_flat_feet.empty() ? "" : " ") + sf::world::kLegNames[l];
    if (feet && st.foot_degraded(l))
      r.degraded_feet += std::string(r.degraded_feet.empty() ? "" : " ") + sf::world::kLegNames[l];
  }
  r.ticks = ticks;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace sf::bench
