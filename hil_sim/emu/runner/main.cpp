// sf_emu_run: one or four emulated feet running their flashed firmware under scripted motion,
// the CAN frames written as a candump log. The feet run in the bench's lockstep (feet.hpp) on
// a simulated foot bus (sf::bus::SimBus: arbitration, bit timing), with the bench's foot
// faults; what differs from the bench is the truth: scripted motion (scenario.hpp) instead of
// MuJoCo, and no host but the frames given with --send. Example:
//   sf_emu_run --image lf.img --scenario static --roll-deg 20 --pitch-deg 10 --duration-s 3 --log lf.log
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "faults.hpp"
#include "feet.hpp"
#include "scenario.hpp"
#include "sf/bus/candump.hpp"
#include "sf/bus/sim_bus.hpp"

using namespace sf::emu;
using namespace sf::emu::runner;

namespace {
void print_summary(const sf::bench::Feet &feet, double virtual_s, double wall_s, size_t frames) {
  std::printf("{\"virtual_s\": %.6f, \"wall_s\": %.3f, \"rtf\": %.2f, \"frames\": %zu, \"feet\": [", virtual_s, wall_s,
              wall_s > 0 ? virtual_s / wall_s : 0.0, frames);
  for (size_t i = 0; i < feet.size(); ++i) {
    const Counters &c = feet.mcu(i).counters();
    const LockupInfo &l = feet.mcu(i).lockup();
    std::printf(
        "%s{\"node\": %u, \"cycles\": %llu, \"resets\": %llu, \"watchdog_resets\": %llu, "
        "\"lockups\": %llu, \"unmodelled\": %llu, \"tx\": %llu, \"rx\": %llu, \"rx_lost\": %llu, "
        "\"awake_mean\": %.1f, \"awake_max\": %llu, \"spi_protocol_errors\": %llu, \"flash_erases\": %llu, "
        "\"flash_programs\": %llu, \"locked\": %s}",
        i ? ", " : "", feet.mcu(i).node_id(), (unsigned long long)c.cycles, (unsigned long long)c.resets,
        (unsigned long long)c.watchdog_resets, (unsigned long long)c.lockups, (unsigned long long)c.unmodelled_accesses,
        (unsigned long long)c.can_tx_frames, (unsigned long long)c.can_rx_frames, (unsigned long long)c.can_rx_lost,
        c.awake_cycles_mean, (unsigned long long)c.awake_cycles_max, (unsigned long long)c.spi_protocol_errors,
        (unsigned long long)c.flash_erases, (unsigned long long)c.flash_programs, l.locked ? "true" : "false");
  }
  std::printf("]}\n");
}
// One line per block: pc size executions instructions stores cycles (hex pc, decimal rest);
// the header names the run's virtual time so per-tick figures can be derived.
bool write_profile(const std::string &path, const FootMcu &foot, double virtual_s) {
  std::ofstream out(path);
  if (!out) return false;
  out << "# sf_emu_run profile: virtual_s " << virtual_s << "\n# pc size executions instructions stores cycles\n";
  char line[96];
  for (const BlockProfile &b : foot.profile()) {
    std::snprintf(line, sizeof line, "%08x %u %llu %u %u %u\n", b.pc, b.size, (unsigned long long)b.executions,
                  b.instructions, b.stores, b.cycles);
    out << line;
  }
  return static_cast<bool>(out);
}
// The runner's trot: LF/RH in phase, RF/LH half a cycle later (fraction of the cycle per leg).
double gait_phase(int leg) { return leg == 1 || leg == 2 ? 0.5 : 0.0; }
}  // namespace

int main(int argc, char **argv) {
  CLI::App app{"Run emulated feet (flashed images) under scripted motion; log CAN frames as candump"};
  std::vector<std::string> images, sends, faults, gdb_specs;
  std::string log_path, send_file, profile_path;
  double duration_s = 1.0;
  uint64_t seed = 1, quantum_us = 100;
  bool summary = false;
  std::string cycle_model = "m4";
  ScenarioParams sp;
  app.add_option("--image", images, "target image written by tools/flash (1 or 4, repeat the option)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--duration-s", duration_s, "virtual time to run")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--seed", seed, "sensor noise seed (same seed, same log)");
  app.add_option("--quantum-us", quantum_us, "lockstep quantum")->check(CLI::Range(1, 100));
  app.add_option("--log", log_path, "candump log of every frame on the bus ('-' = stdout)");
  app.add_option("--send", sends, "frame for the feet, '(seconds.micros) can0 ID##FDATA' or 'T ID##FDATA'");
  app.add_option("--send-file", send_file, "candump file of frames for the feet")->check(CLI::ExistingFile);
  app.add_option("--fault", faults, "fault injection '[T@][NODE:]NAME[=VALUE]' (see faults.hpp), repeatable");
  app.add_option("--cycle-model", cycle_model,
                 "m4 (Cortex-M4 cycles per instruction, zero flash wait states), silicon (m4 plus flash "
                 "wait states through the ART accelerator, branch direction, APB wait states) or 1cpi "
                 "(one per instruction)")
      ->check(CLI::IsMember({"m4", "silicon", "1cpi"}));
  app.add_option("--profile", profile_path,
                 "write executions, instructions, stores and cycles per translated block of the first foot "
                 "(hil_sim/emu/tools/profile_report.py maps them to firmware functions)");
  app.add_option("--gdb", gdb_specs,
                 "GDB server for a foot on 127.0.0.1: PORT (first foot) or NODE=PORT; the foot waits for GDB "
                 "before its first instruction (repeatable, see hil_sim/emu/README.md)");
  app.add_flag("--summary", summary, "print a JSON summary (counters per foot, real-time factor)");
  app.add_option("--scenario", sp.kind, "static | tilt_ramp | gait | impacts");
  app.add_option("--roll-deg", sp.roll_deg, "tilt roll (static, end of ramp)");
  app.add_option("--pitch-deg", sp.pitch_deg, "tilt pitch (static, end of ramp)");
  app.add_option("--ramp-s", sp.ramp_s, "tilt_ramp duration");
  app.add_option("--load-n", sp.load_n, "normal force in stance");
  app.add_option("--gait-period-s", sp.gait_period_s, "gait cycle");
  app.add_option("--duty", sp.duty, "gait stance fraction");
  app.add_option("--swing-pitch-deg", sp.swing_pitch_deg, "gait swing pitch amplitude");
  app.add_option("--impact-n", sp.impact_n, "touchdown force spike");
  app.add_option("--impact-g", sp.impact_g, "touchdown acceleration spike");
  app.add_option("--impact-period-s", sp.impact_period_s, "impacts: period");
  app.add_option("--temperature-c", sp.temperature_c, "sensor temperature");
  app.add_option("--torque-x-nm", sp.torque_x_nm, "ankle moment about x in stance (foot frame)");
  app.add_option("--torque-y-nm", sp.torque_y_nm, "ankle moment about y in stance (foot frame)");
  app.add_option("--torque-z-nm", sp.torque_z_nm, "ankle moment about z in stance (foot frame)");
  CLI11_PARSE(app, argc, argv);
  if (images.size() != 1 && images.size() != 4) {
    std::cerr << "sf_emu_run: give one --image or four (LF, RF, LH, RH)\n";
    return 2;
  }
  try {
    const Scenario scenario(sp);
    sf::bus::SimBus bus("foot_bus", sf::bus::BitRates{}, seed * 2 + 1);
    FootMcu::Options options;
    options.m4_cycle_model = cycle_model != "1cpi";
    options.silicon_timing = cycle_model == "silicon";
    options.profile = !profile_path.empty();
    sf::bench::Feet feet(bus, images, seed, options);
    std::vector<sf::bench::FootFault> foot_faults;
    for (const std::string &text : faults) foot_faults.push_back(parse_fault(text));
    feet.schedule(foot_faults);
    for (const std::string &text : gdb_specs) feet.serve_gdb(parse_gdb_endpoint(text));
    const int host_port = bus.attach("host");
    std::vector<CanFdFrame> host_frames;
    std::vector<std::string> lines = sends;
    if (!send_file.empty()) {
      std::ifstream in(send_file);
      for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line[0] != '#') lines.push_back(line);
      }
    }
    for (const std::string &text : lines) {
      std::string s = text, error;
      uint64_t t_ns = 0;
      if (!s.empty() && s[0] != '(') {  // "T ID##..." shorthand
        const size_t space = s.find(' ');
        if (space == std::string::npos) {
          std::cerr << "sf_emu_run: --send '" << text << "': expected 'T ID#DATA'\n";
          return 2;
        }
        t_ns = static_cast<uint64_t>(std::stod(s.substr(0, space)) * 1e9 + 0.5);
        s = s.substr(space + 1);
      }
      auto frame = sf::bus::parse_candump(s, error);
      if (!frame) {
        std::cerr << "sf_emu_run: --send '" << text << "': " << error << "\n";
        return 2;
      }
      if (t_ns) frame->t_ns = t_ns;
      host_frames.push_back(*frame);
    }
    std::stable_sort(host_frames.begin(), host_frames.end(),
                     [](const CanFdFrame &a, const CanFdFrame &b) { return a.t_ns < b.t_ns; });
    std::ofstream file;
    std::ostream *log = nullptr;
    if (log_path == "-") {
      log = &std::cout;
    } else if (!log_path.empty()) {
      file.open(log_path);
      if (!file) {
        std::cerr << "sf_emu_run: cannot write " << log_path << "\n";
        return 2;
      }
      log = &file;
    }
    size_t frames = 0;  // every frame the bus carried, the host's included
    bus.set_tap([&](const sf::bus::Frame &f) {
      ++frames;
      if (log) *log << sf::bus::candump_line(f, "can0", (f.flags & kCanFdFlagFdf) != 0);
    });
    const auto wall0 = std::chrono::steady_clock::now();  // reporting only, never pacing
    const auto end_ns = static_cast<uint64_t>(duration_s * 1e9 + 0.5);
    const uint64_t quantum_ns = quantum_us * 1000;
    size_t next_host_frame = 0;
    for (uint64_t now = 0; now < end_ns;) {
      const uint64_t next = std::min(end_ns, now + quantum_ns);
      // Host frames due in this quantum go on the bus (at their time: the bus holds them).
      for (; next_host_frame < host_frames.size() && host_frames[next_host_frame].t_ns < next; ++next_host_frame)
        bus.submit(host_port, host_frames[next_host_frame]);
      const double t_s = static_cast<double>(now) * 1e-9;
      feet.run_until(next, [&](int leg) { return scenario.truth(t_s, gait_phase(leg) * scenario.gait_period_s()); });
      bus.advance_to(next);
      feet.deliver();
      now = next;
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (summary) print_summary(feet, duration_s, wall_s, frames);
    if (!profile_path.empty() && !write_profile(profile_path, feet.mcu(0), duration_s)) {
      std::cerr << "sf_emu_run: cannot write " << profile_path << "\n";
      return 2;
    }
  } catch (const std::exception &e) {
    std::cerr << "sf_emu_run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
