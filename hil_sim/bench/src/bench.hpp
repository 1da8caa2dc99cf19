// One bench run: the MuJoCo world, the foot bus and the robot bus on one virtual clock,
// stepped per 400 Hz control tick; in host mode in lockstep with the host over the sockets.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scenario.hpp"
#include "sf/emu/foot_mcu.hpp"

namespace sf::bench {

struct RunOptions {
  std::string out_dir;     // logs, truth, summary, sockets
  std::string model_path;  // MuJoCo model (generated at build time)
  bool realtime = false;   // pace ticks to the wall clock (outputs stay identical)
  bool force_passive = false;
  std::string feet_dir;  // overrides the scenario's feet.images (LF.img .. RH.img)
  bool quiet = false;
  unsigned feet_threads = 1;  // threads the four emulated feet run on (outputs unchanged)
  // GDB servers on emulated feet (hil_sim --gdb LF=PORT): each waits for its client before
  // its foot's first instruction; while a foot is halted the whole bench waits.
  std::vector<sf::emu::GdbEndpoint> gdb;
};

// Threads for the feet by default: one per core, at most one per foot.
unsigned default_feet_threads();

struct RunResult {
  bool fell = false;
  uint64_t ticks = 0;
  double wall_s = 0.0;                                     // measured, printed, never written into the outputs
  std::string slipped_feet, not_flat_feet, degraded_feet;  // "LF RH", empty: none
};

class BenchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

RunResult run_bench(const Scenario &scenario, const RunOptions &options);

constexpr uint64_t kTickNs = 2'500'000;  // 400 Hz control tick

}  // namespace sf::bench
