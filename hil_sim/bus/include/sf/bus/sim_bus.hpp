// A simulated CAN FD bus on the bench's virtual clock: nodes (ports) submit frames, the bus
// arbitrates by ID (lowest wins, as the dominant bits of a lower ID win on the wire), puts
// one frame at a time on the wire for its bit-timed duration and delivers it at its end to
// every other port. It measures its load and injects faults (drop, corrupt) from a seeded
// generator, so equal inputs and seed give equal traffic.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sf/bus/bit_timing.hpp"
#include "sf/bus/frame.hpp"

namespace sf::bus {

enum class FaultKind { drop, corrupt, delay, bus_off };

// A fault on frames whose ID matches (id_mask 0 = every frame) in [start_ns, end_ns).
// drop: the frame occupies the wire but no receiver gets it (an error frame would follow on
// a real bus; the lost frame is what matters to the receivers' counters).
// corrupt: one payload bit flips after the CAN CRC (as a faulty gateway or buffer would do),
// so only the E2E CRC can catch it.
// delay: the receivers get the frame delay_ns after it left the wire (a gateway or a
// receiver's queue that holds it), in the order the frames were delayed.
// bus_off: the bus carries nothing: frames ready in the window never reach the wire (the
// controllers are bus-off; what they queued is lost), the wire is idle, probability ignored.
struct Fault {
  FaultKind kind = FaultKind::drop;
  double probability = 1.0;
  uint32_t id = 0, id_mask = 0;
  uint64_t start_ns = 0, end_ns = UINT64_MAX;
  uint64_t delay_ns = 0;             // delay only
  uint64_t max_frames = UINT64_MAX;  // faults at most this many frames, then stops
  uint64_t hits = 0;                 // frames faulted so far
};

struct BusStats {
  uint64_t frames = 0, dropped = 0, corrupted = 0, delayed = 0, bus_off_lost = 0, stuff_bits = 0;
  uint64_t busy_ns = 0;
  uint64_t window_busy_ns = 0, window_start_ns = 0;  // current load window
  double max_window_load = 0.0;                      // worst 100 ms window so far
  std::map<uint32_t, uint64_t> frames_per_id;
};

class SimBus {
 public:
  using Tap = std::function<void(const Frame &)>;  // every frame that reached the receivers

  SimBus(std::string name, BitRates rates, uint64_t seed);

  int attach(const std::string &port_name);  // returns the port id
  const std::string &port_name(int port) const { return ports_.at(port).name; }
  void add_fault(const Fault &fault) { faults_.push_back(fault); }
  // Frames of this ID are never faulted (the bench's own lockstep handshake: it is the
  // bench's clock, not traffic of the robot).
  void exempt_from_faults(uint32_t id) { exempt_.push_back(id); }
  void set_tap(Tap tap) { tap_ = std::move(tap); }

  // Queues a frame; it may start at frame.t_ns at the earliest. Throws on a bad length.
  void submit(int port, const Frame &frame);
  // Runs the bus until now_ns: every frame whose transmission ends at or before now_ns is
  // delivered to the other ports' receive queues.
  void advance_to(uint64_t now_ns);
  // Oldest delivered frame for a port; false when none.
  bool receive(int port, Frame &frame);
  bool idle() const { return pending_.empty() && !on_wire_ && delayed_.empty(); }
  uint64_t now_ns() const { return now_ns_; }

  const std::string &name() const { return name_; }
  const BusStats &stats() const { return stats_; }
  double load(uint64_t over_ns) const;  // busy fraction of [0, over_ns]
  const BitRates &rates() const { return rates_; }

  static constexpr uint64_t kLoadWindowNs = 100'000'000;

 private:
  struct Pending {
    Frame frame;
    int port;
    uint64_t seq;
  };
  struct Port {
    std::string name;
    std::deque<Frame> rx;
  };
  struct Delayed {
    Frame frame;
    int port;
    uint64_t release_ns;
  };
  double uniform();
  bool exempt(uint32_t id) const;
  bool bus_off_at(uint64_t t_ns) const;
  void finish(const Pending &p, uint64_t start_ns, uint64_t end_ns, unsigned stuff_bits);
  void deliver(const Frame &f, int from_port);
  void release_delayed(uint64_t now_ns);
  void account_busy(uint64_t start_ns, uint64_t end_ns);

  std::string name_;
  BitRates rates_;
  uint64_t rng_state_;
  std::vector<Port> ports_;
  std::vector<Pending> pending_;
  std::vector<Fault> faults_;
  std::vector<uint32_t> exempt_;
  std::deque<Delayed> delayed_;  // by release time, then in the order they were delayed
  Tap tap_;
  uint64_t seq_ = 0;
  uint64_t now_ns_ = 0;
  uint64_t wire_free_ns_ = 0;       // end of the last frame on the wire
  std::optional<Pending> on_wire_;  // won arbitration, transmitting
  uint64_t on_wire_start_ns_ = 0, on_wire_end_ns_ = 0;
  unsigned on_wire_stuff_bits_ = 0;
  BusStats stats_;
};

}  // namespace sf::bus
