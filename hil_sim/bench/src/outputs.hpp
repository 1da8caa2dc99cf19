// The run's files: truth signals (CSV, one row per control tick) and the summary (JSON).
// Only virtual-time quantities go in, so equal runs give byte-identical files.
#pragma once

#include <array>
#include <cstdio>
#include <string>

#include "foot_health.hpp"
#include "scenario.hpp"
#include "sf/bus/sim_bus.hpp"
#include "sf/world/world.hpp"
#include "slip.hpp"

namespace sf::bench {

// Slope of the V's plank a now (the ramp of variable_pitch), 0 without planks.
double plank_a_slope_deg(const sf::world::World &world);

class TruthCsv {
 public:
  explicit TruthCsv(const std::string &path);
  ~TruthCsv();
  TruthCsv(const TruthCsv &) = delete;
  TruthCsv &operator=(const TruthCsv &) = delete;
  // One row: the world's state, each foot's truth (World::foot) and the slip detector's tick.
  void row(const sf::world::World &world, const std::array<sf::world::FootTruth, sf::world::kLegs> &feet,
           const SlipDetector &slip);

 private:
  std::FILE *file_;
};

struct RunStats {
  uint64_t ticks = 0;
  double sim_time_s = 0.0;
  bool fell = false;
  double min_base_height_change_m = 0.0;
  double max_tilt_deg = 0.0;
  uint64_t bad_robot_frames = 0, torque_commands = 0, stale_commands = 0;
  int emulated_feet = 0;
  // Slip and sole tilt per foot (SlipDetector, slip.hpp) and the friction they are against.
  std::array<FootSlip, sf::world::kLegs> slip{};
  double friction = 0.0;
  uint64_t foot_resets = 0, foot_lockups = 0;
  // The bench's own robustness: packets its sockets refused (not a canfd_frame), frames a
  // client did not read in time, frames of a second robot-bus client (host mode).
  struct SocketStats {
    uint64_t rejected = 0, overflow = 0, foreign = 0;
  };
  SocketStats foot_socket, robot_socket;
  // Per foot: how it streamed and what its MCU went through (emulated feet only).
  std::array<FootStreamStats, sf::world::kLegs> foot_stream{};
  std::array<uint64_t, sf::world::kLegs> foot_mcu_resets{}, foot_power_losses{};
  std::array<bool, sf::world::kLegs> foot_locked{};
  uint64_t foot_faults_applied = 0;
  // Degraded: a stream gap over FootHealth::kMaxGapNs, a frame flagging a fault or invalid
  // data after bring-up, a reset beyond the power-on one, a power loss or a lockup.
  bool foot_degraded(int leg) const;
};

void write_summary(const std::string &path, const Scenario &sc, const sf::world::World &world, const RunStats &stats,
                   const sf::bus::SimBus &foot_bus, const sf::bus::SimBus &robot_bus);

}  // namespace sf::bench
