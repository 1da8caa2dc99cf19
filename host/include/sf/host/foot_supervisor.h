// Foot supervision: turns what the foot driver sees into events and keeps every foot
// commanded. Per foot and tick it notices a stream going stale and coming back, fault bits
// rising and clearing, a reboot (Heartbeat uptime went back) and a foot in the wrong mode or
// rate; it re-commands the mode (rate-limited) when the Heartbeat disagrees with what the
// host wants or the stream has been silent too long, and sends ClearFaults when a fault has
// stood for a while (the firmware's flags are live, so this only restarts its counters and
// its CAN hysteresis). Every transition goes to the event sink with its reason. No heap.
#pragma once

#include <array>
#include <cstdint>

#include "sf/host/foot_driver.h"

namespace sf::host {

enum class FootEventKind {
  kStale,
  kRecovered,
  kFault,
  kFaultCleared,
  kRebooted,
  kRecommanded,
  kClearFaults,
  kCounters,  // the foot's own error counters (Heartbeat) went up
};
const char *foot_event_name(FootEventKind k);

struct FootEvent {
  int leg = 0;
  FootEventKind kind = FootEventKind::kStale;
  char reason[96] = {};
};

// Receives events as they happen (footd logs them).
class FootEventSink {
 public:
  virtual ~FootEventSink() = default;
  virtual void on_foot_event(const FootEvent &e) = 0;
};

struct FootSupervisorSettings {
  FootMode mode = FootMode::kStream;
  int state_rate_hz = 400;
  uint64_t recommand_after_stale_us = 50000;  // a stream silent this long is re-commanded
  uint64_t recommand_period_us = 100000;      // at most one mode command per foot per 100 ms
  uint64_t clear_faults_after_us = 500000;    // a fault bit up this long gets a ClearFaults
  uint64_t clear_faults_period_us = 1000000;  // ... at most once a second per foot
  uint64_t counters_period_us = 1000000;      // counter increases reported at most once a second
  // A foot's first frames flag the sensors it is still bringing up: fault events start with
  // its first fault-free frame, or this long after its first frame.
  uint64_t bring_up_us = 1000000;
};

struct FootSupervisorCounters {
  uint64_t stale = 0, recovered = 0, faults = 0, faults_cleared = 0, reboots = 0, recommands = 0, clear_faults = 0,
           counter_reports = 0;
};

class FootSupervisor {
 public:
  FootSupervisor(FootDriver &driver, const FootSupervisorSettings &settings, FootEventSink *sink);

  // Once per control tick, after the driver has drained the link.
  void update(uint64_t now_us);
  // The commands of the first tick: every foot to the wanted mode and rate.
  void command_all(uint64_t now_us);

  const FootSupervisorCounters &counters(int leg) const { return counters_[static_cast<size_t>(leg)]; }
  FootSupervisorCounters totals() const;

 private:
  struct Track {
    bool heard = false, stale = true;
    bool brought_up = false;  // fault-free once, or bring_up_us after the first frame
    uint64_t first_heard_us = 0;
    uint8_t faults = 0;
    uint64_t fault_since_us = 0;
    uint64_t heartbeats = 0;
    uint32_t uptime_ms = 0;
    bool mode_wrong = false;
    std::array<uint16_t, kFootCounters> counters{};    // at the last Heartbeat
    std::array<uint32_t, kFootCounters> unreported{};  // increases not yet reported
    uint64_t last_counters_us = 0;
    char mode_reason[64] = {};
    bool commanded = false;
    uint64_t last_command_us = 0, last_clear_us = 0;
  };
  void emit(int leg, FootEventKind kind, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
  void check_heartbeat(int leg, const FootState &f, Track &t);
  void report_counters(int leg, Track &t, uint64_t now_us);
  void check_faults(int leg, const FootState &f, Track &t, uint64_t now_us);
  void recommand_if_needed(int leg, const FootState &f, Track &t, uint64_t now_us);

  FootDriver &driver_;
  FootSupervisorSettings s_;
  FootEventSink *sink_;
  std::array<Track, kNumLegs> track_{};
  std::array<FootSupervisorCounters, kNumLegs> counters_{};
};

}  // namespace sf::host
