// Emulated feet (sf::emu::FootMcu running the firmware image flashed by tools/flash) on a
// simulated foot bus, in lockstep on one virtual clock: the bench (four feet, MuJoCo's truth)
// and the emulator's runner sf_emu_run (one or four feet, scripted truth) both step them
// here. A caller hands each foot its sensor truth, runs the MCUs to a time (quantum by
// quantum), puts what they sent onto the bus, advances the bus and delivers what it carried
// to each foot's FDCAN. The MCUs run on up to `threads` threads (StepPool); their frames go
// onto the bus afterwards, foot by foot in order, so the bus sees the same frames in every case.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "foot_health.hpp"
#include "sf/bus/sim_bus.hpp"
#include "sf/emu/foot_mcu.hpp"
#include "sf/emu/mcu_fault.hpp"
#include "step_pool.hpp"

namespace sf::bench {

// A fault of one emulated foot (or of every foot, leg -1) from start_ns to end_ns (an instant
// fault, reset, has no end).
struct FootFault {
  int leg = -1;
  sf::emu::McuFault kind = sf::emu::McuFault::reset;
  double value = 0.0;
  uint64_t start_ns = 0, end_ns = UINT64_MAX;
};

class Feet {
 public:
  // The sensor truth of the foot of one leg (0..3 = LF..RH) for the next run.
  using TruthOf = std::function<sf::emu::SensorTruth(int leg)>;

  // One foot per image, each flashed as its own node (options.seed + 16 * seed per image
  // index: equal seeds, equal runs).
  Feet(sf::bus::SimBus &bus, const std::vector<std::string> &images, uint64_t seed, sf::emu::FootMcu::Options options,
       unsigned threads = 1);
  // The bench's four feet: image_dir holds LF.img, RF.img, LH.img, RH.img. The images are not
  // written back (persist_flash off), so every run starts from the same flash.
  Feet(sf::bus::SimBus &bus, const std::string &image_dir, uint64_t seed, unsigned threads = 1);
  ~Feet();

  // Runs the MCUs from their current time to t_ns with the given truth.
  void run_until(uint64_t t_ns, const TruthOf &truth);
  // The same in two halves: begin() hands the MCUs the truth (copied) and starts them on the
  // worker threads; finish() joins them and puts their frames on the bus. Between the two
  // the caller may step the physics on (the MCUs no longer read the truth).
  void begin(uint64_t t_ns, const TruthOf &truth);
  void finish();
  // Hands the frames the bus delivered to each foot's port to that MCU.
  void deliver();
  // Foot faults, switched on and off before the MCUs run past their start and end time.
  void schedule(const std::vector<FootFault> &faults);
  uint64_t faults_applied() const { return faults_applied_; }
  const FootHealth &health() const { return health_; }

  size_t size() const { return mcus_.size(); }
  // The i-th foot (the bench's four: i = leg) and its leg.
  const sf::emu::FootMcu &mcu(size_t i) const { return *mcus_[i]; }
  int leg(size_t i) const { return legs_[i]; }
  // A GDB server on one foot (node 1..4 = LF..RH; node 0: the first foot), waiting for its
  // client (FootMcu::serve_gdb).
  void serve_gdb(const sf::emu::GdbEndpoint &endpoint);
  unsigned threads() const { return pool_.threads(); }

 private:
  void run_foot(size_t i, uint64_t t_ns);
  void apply_faults(uint64_t now_ns);
  struct Scheduled {
    FootFault fault;
    bool on = false, done = false;
  };

  sf::bus::SimBus &bus_;
  std::vector<std::unique_ptr<sf::emu::FootMcu>> mcus_;
  std::vector<int> legs_;                               // leg of each foot (node - 1)
  std::vector<int> ports_;                              // bus port of each foot
  std::vector<std::vector<sf::emu::CanFdFrame>> sent_;  // this run's frames of each foot
  StepPool pool_;
  std::vector<Scheduled> faults_;
  FootHealth health_;
  uint64_t faults_applied_ = 0;
};

}  // namespace sf::bench
