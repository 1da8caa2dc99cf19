// Benchmarks (make bench): real-time factor of MuJoCo alone (model + terrain + PD hold) and of
// the full passive bench (world, 4 emulated feet, both buses, sockets, logs) on the same scenario, measured in
// the same process, and their ratio. JSON lines {"name", "value", "unit"} on stdout.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench.hpp"
#include "sf/protocol.hpp"
#include "sf/world/pd_hold.hpp"

namespace {

double mujoco_alone_rtf(const sf::bench::Scenario &sc, double sim_s) {
  sf::world::World world(sf::world::default_model_path(), sc.terrain, sc.start);
  const auto t0 = std::chrono::steady_clock::now();
  const uint64_t end_ns = static_cast<uint64_t>(sim_s * 1e9);
  while (world.time_ns() < end_ns) {
    world.set_joint_torques(sf::world::pd_hold_torques(sc.gains, sc.start.joints_rad, world.joints()));
    world.step();
  }
  return sim_s / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// The four feet's images, flashed by tools/flash from the firmware ELF of the cross build.
std::string flash_feet(const std::filesystem::path &dir) {
  const char *cross = std::getenv("SF_CROSS");
  const std::filesystem::path elf = std::filesystem::path(cross ? cross : "build/firmware") / "foot.elf";
  if (!std::filesystem::exists(elf)) throw std::runtime_error(elf.string() + " not built");
  std::filesystem::create_directories(dir);
  for (const char *node : sf::proto::kFeetNames) {
    const std::string cmd = "tools/flash " + elf.string() + " --image " +
                            (dir / (std::string(node) + ".img")).string() + " --node " + node + " > /dev/null";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
  }
  return dir.string();
}

int main() try {
  sf::bench::Scenario sc = sf::bench::load_scenario("hil_sim/scenarios/v_planks_pitch.yaml");
  sc.duration_s = 10.0;
  const double mujoco = mujoco_alone_rtf(sc, sc.duration_s);
  sf::bench::RunOptions opt;
  opt.out_dir = (std::filesystem::path("out/bench") / "hil_rtf").string();
  opt.model_path = sf::world::default_model_path();
  opt.force_passive = true;
  opt.quiet = true;
  opt.feet_dir = flash_feet("out/bench/hil_feet");
  opt.feet_threads = 1;
  const double bench_1thread = sc.duration_s / sf::bench::run_bench(sc, opt).wall_s;
  opt.feet_threads = sf::bench::default_feet_threads();
  const double bench = sc.duration_s / sf::bench::run_bench(sc, opt).wall_s;
  std::printf(
      "{\"name\": \"mujoco.rtf\", \"value\": %.3f, \"unit\": \"x real time\", "
      "\"scenario\": \"%s\", \"physics_step_s\": 0.0005}\n",
      mujoco, sc.name.c_str());
  std::printf(
      "{\"name\": \"bench.rtf\", \"value\": %.3f, \"unit\": \"x real time\", "
      "\"scenario\": \"%s\", \"mode\": \"passive\", \"emulated_feet\": 4, \"feet_threads\": %u}\n",
      bench, sc.name.c_str(), opt.feet_threads);
  std::printf(
      "{\"name\": \"bench.rtf_1thread\", \"value\": %.3f, \"unit\": \"x real time\", "
      "\"scenario\": \"%s\", \"mode\": \"passive\", \"emulated_feet\": 4, \"feet_threads\": 1}\n",
      bench_1thread, sc.name.c_str());
  std::printf("{\"name\": \"bench.cost_ratio\", \"value\": %.3f, \"unit\": \"mujoco.rtf / bench.rtf\"}\n",
              mujoco / bench);
  return 0;
} catch (const std::exception &e) {
  std::fprintf(stderr, "bench_hil_rtf: %s\n", e.what());
  return 1;
}
