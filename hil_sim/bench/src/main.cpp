// hil_sim: runs one bench scenario. Exit 0 on a completed run where the robot stood, 1 if
// it fell, 2 on bad usage, a bad scenario or a failed run (message on stderr).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>

#include "bench.hpp"
#include "sf/world/world.hpp"

int main(int argc, char **argv) {
  CLI::App app{"HIL bench: ANYmal C on sensorized feet in MuJoCo, simulated CAN FD buses"};
  std::string scenario_path, out_dir, model, feet;
  std::vector<std::string> gdb;
  bool realtime = false, passive = false, quiet = false;
  unsigned threads = sf::bench::default_feet_threads();
  app.add_option("--scenario", scenario_path, "scenario file (YAML)")->required();
  app.add_option("--out", out_dir, "output directory (default out/hil/<scenario name>)");
  app.add_flag("--realtime", realtime, "pace the run to the wall clock (outputs unchanged)");
  app.add_flag("--passive", passive, "no host: the bench holds the joints with its own PD");
  app.add_option("--model", model, "MuJoCo model (default: the one generated at build time)");
  app.add_option("--feet", feet, "folder with the feet's images LF.img .. RH.img (tools/flash)");
  app.add_option("--threads", threads,
                 "threads for the emulated feet (default: one per core, at most 4); outputs do not depend on it")
      ->check(CLI::Range(1u, 4u));
  app.add_flag("--quiet", quiet, "no progress messages");
  app.add_option("--gdb", gdb,
                 "GDB server on 127.0.0.1 for an emulated foot, FOOT=PORT (e.g. LF=3333; repeatable); "
                 "the foot waits for GDB, the bench waits while it is halted (hil_sim/emu/README.md)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp &e) {
    return app.exit(e);  // --help: the text on stdout, exit 0
  } catch (const CLI::ParseError &e) {
    // CLI11's own codes (105 for a failed check, 106 for extras, ...) are not ours: every
    // usage error exits 2 with the message and the usage line.
    std::fprintf(stderr, "hil_sim: %s\nRun with --help for the options.\n", e.what());
    return 2;
  }
  try {
    const sf::bench::Scenario sc = sf::bench::load_scenario(scenario_path);
    sf::bench::RunOptions opt;
    opt.out_dir = out_dir.empty() ? (std::filesystem::path("out/hil") / sc.name).string() : out_dir;
    opt.model_path = model.empty() ? sf::world::default_model_path() : model;
    opt.realtime = realtime;
    opt.force_passive = passive;
    opt.quiet = quiet;
    opt.feet_dir = feet;
    opt.feet_threads = threads;
    for (const std::string &text : gdb) opt.gdb.push_back(sf::emu::parse_gdb_endpoint(text));
    const sf::bench::RunResult r = sf::bench::run_bench(sc, opt);
    if (!quiet)
      std::fprintf(stderr, "hil_sim: %s: %llu ticks, %.2f s simulated in %.2f s wall (%.1fx), %s%s%s%s%s%s%s\n",
                   sc.name.c_str(), static_cast<unsigned long long>(r.ticks), r.ticks * 0.0025, r.wall_s,
                   r.wall_s > 0 ? r.ticks * 0.0025 / r.wall_s : 0.0, r.fell ? "FELL" : "stood",
                   r.slipped_feet.empty() ? "" : "; slipped: ", r.slipped_feet.c_str(),
                   r.not_flat_feet.empty() ? "" : "; soles not flat: ", r.not_flat_feet.c_str(),
                   r.degraded_feet.empty() ? "" : "; degraded feet: ", r.degraded_feet.c_str());
    return r.fell ? 1 : 0;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "hil_sim: %s\n", e.what());
    return 2;
  }
}
