#include "sf/host/foot_supervisor.h"

#include <cstdarg>
#include <cstdio>

namespace sf::host {
namespace {

const char *mode_name(FootMode m) {
  switch (m) {
    case FootMode::kIdle: return "idle";
    case FootMode::kStream: return "stream";
    default: return "stream_raw";
  }
}

// "Fault_ImuSole+Fault_Can" for a mask of FootState fault bits.
void fault_names(uint8_t mask, char *out, size_t size) {
  size_t n = 0;
  out[0] = '\0';
  for (size_t k = 0; k < kFootFaultNames.size(); ++k) {
    if (!(mask & (1u << k))) continue;
    const int w = std::snprintf(out + n, size - n, "%s%s", n ? "+" : "", kFootFaultNames[k]);
    if (w < 0 || static_cast<size_t>(w) >= size - n) return;
    n += static_cast<size_t>(w);
  }
}

}  // namespace

const char *foot_event_name(FootEventKind k) {
  switch (k) {
    case FootEventKind::kStale: return "stale";
    case FootEventKind::kRecovered: return "recovered";
    case FootEventKind::kFault: return "fault";
    case FootEventKind::kFaultCleared: return "fault cleared";
    case FootEventKind::kRebooted: return "rebooted";
    case FootEventKind::kRecommanded: return "re-commanded";
    case FootEventKind::kCounters: return "counters";
    default: return "clear faults sent";
  }
}

FootSupervisor::FootSupervisor(FootDriver &driver, const FootSupervisorSettings &settings, FootEventSink *sink)
    : driver_(driver), s_(settings), sink_(sink) {}

FootSupervisorCounters FootSupervisor::totals() const {
  FootSupervisorCounters t;
  for (const FootSupervisorCounters &c : counters_) {
    t.stale += c.stale;
    t.recovered += c.recovered;
    t.faults += c.faults;
    t.faults_cleared += c.faults_cleared;
    t.reboots += c.reboots;
    t.recommands += c.recommands;
    t.clear_faults += c.clear_faults;
    t.counter_reports += c.counter_reports;
  }
  return t;
}

void FootSupervisor::emit(int leg, FootEventKind kind, const char *fmt, ...) {
  FootSupervisorCounters &c = counters_[static_cast<size_t>(leg)];
  switch (kind) {
    case FootEventKind::kStale: ++c.stale; break;
    case FootEventKind::kRecovered: ++c.recovered; break;
    case FootEventKind::kFault: ++c.faults; break;
    case FootEventKind::kFaultCleared: ++c.faults_cleared; break;
    case FootEventKind::kRebooted: ++c.reboots; break;
    case FootEventKind::kRecommanded: ++c.recommands; break;
    case FootEventKind::kClearFaults: ++c.clear_faults; break;
    case FootEventKind::kCounters: ++c.counter_reports; break;
  }
  if (sink_ == nullptr) return;
  FootEvent e;
  e.leg = leg;
  e.kind = kind;
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(e.reason, sizeof e.reason, fmt, ap);
  va_end(ap);
  sink_->on_foot_event(e);
}

void FootSupervisor::command_all(uint64_t now_us) {
  driver_.set_mode(-1, s_.mode, s_.state_rate_hz, 0);
  for (Track &t : track_) {
    t.commanded = true;
    t.last_command_us = now_us;
  }
}

void FootSupervisor::check_heartbeat(int leg, const FootState &f, Track &t) {
  if (f.heartbeats == t.heartbeats) return;
  const bool first = t.heartbeats == 0;
  t.heartbeats = f.heartbeats;
  const bool rebooted = !first && f.uptime_ms < t.uptime_ms;
  if (rebooted) {
    emit(leg, FootEventKind::kRebooted, "Heartbeat uptime went back from %u to %u ms", t.uptime_ms, f.uptime_ms);
  }
  t.uptime_ms = f.uptime_ms;
  // Counter increases since the last Heartbeat (a reboot or ClearFaults restarts them at 0).
  for (size_t k = 0; k < f.counters.size(); ++k) {
    if (!first && f.counters[k] > t.counters[k]) t.unreported[k] += f.counters[k] - t.counters[k];
    if (!first && rebooted) t.unreported[k] += f.counters[k];
    t.counters[k] = f.counters[k];
  }
  t.mode_wrong = f.mode != s_.mode || f.state_rate_hz != s_.state_rate_hz;
  if (t.mode_wrong) {
    std::snprintf(t.mode_reason, sizeof t.mode_reason, "Heartbeat shows %s at %u Hz", mode_name(f.mode),
                  f.state_rate_hz);
  }
}

void FootSupervisor::report_counters(int leg, Track &t, uint64_t now_us) {
  if (t.last_counters_us != 0 && now_us - t.last_counters_us < s_.counters_period_us) return;
  char text[96];
  size_t n = 0;
  text[0] = '\0';
  for (size_t k = 0; k < t.unreported.size(); ++k) {
    if (t.unreported[k] == 0) continue;
    const int w =
        std::snprintf(text + n, sizeof text - n, "%s%s +%u", n ? ", " : "", kFootCounterNames[k], t.unreported[k]);
    t.unreported[k] = 0;
    if (w > 0 && static_cast<size_t>(w) < sizeof text - n) n += static_cast<size_t>(w);
  }
  if (n == 0) return;
  t.last_counters_us = now_us;
  emit(leg, FootEventKind::kCounters, "%s", text);
}

void FootSupervisor::check_faults(int leg, const FootState &f, Track &t, uint64_t now_us) {
  if (!t.brought_up) {
    if (!f.received) return;
    t.brought_up = f.fault_mask() == 0 || now_us - t.first_heard_us >= s_.bring_up_us;
    if (!t.brought_up) return;
  }
  const uint8_t mask = f.received ? f.fault_mask() : 0;
  char names[96];
  if (const uint8_t risen = mask & ~t.faults) {
    fault_names(risen, names, sizeof names);
    emit(leg, FootEventKind::kFault, "%s", names);
  }
  if (const uint8_t cleared = t.faults & ~mask) {
    fault_names(cleared, names, sizeof names);
    emit(leg, FootEventKind::kFaultCleared, "%s", names);
  }
  if (mask != 0 && t.faults == 0) t.fault_since_us = now_us;
  t.faults = mask;
  if (mask != 0 && now_us - t.fault_since_us >= s_.clear_faults_after_us &&
      (t.last_clear_us == 0 || now_us - t.last_clear_us >= s_.clear_faults_period_us)) {
    driver_.clear_faults(leg);
    t.last_clear_us = now_us;
    fault_names(mask, names, sizeof names);
    emit(leg, FootEventKind::kClearFaults, "%s up for %.0f ms", names,
         static_cast<double>(now_us - t.fault_since_us) * 1e-3);
  }
}

void FootSupervisor::recommand_if_needed(int leg, const FootState &f, Track &t, uint64_t now_us) {
  char reason[96];
  if (f.stale && now_us >= s_.recommand_after_stale_us && (!f.received || f.age_us >= s_.recommand_after_stale_us)) {
    if (f.received) {
      std::snprintf(reason, sizeof reason, "no FootState for %.0f ms", static_cast<double>(f.age_us) * 1e-3);
    } else {
      std::snprintf(reason, sizeof reason, "never heard");
    }
  } else if (t.mode_wrong) {
    std::snprintf(reason, sizeof reason, "%s", t.mode_reason);
  } else {
    return;
  }
  if (t.commanded && now_us - t.last_command_us < s_.recommand_period_us) return;
  driver_.set_mode(leg, s_.mode, s_.state_rate_hz, 0);
  t.commanded = true;
  t.last_command_us = now_us;
  t.mode_wrong = false;  // until the next Heartbeat says otherwise
  emit(leg, FootEventKind::kRecommanded, "%s; want %s at %d Hz", reason, mode_name(s_.mode), s_.state_rate_hz);
}

void FootSupervisor::update(uint64_t now_us) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const FootState &f = driver_.foot(leg);
    Track &t = track_[static_cast<size_t>(leg)];
    if (f.received && !t.heard) {
      t.heard = true;
      t.first_heard_us = now_us;
    } else if (t.heard && f.stale && !t.stale) {
      emit(leg, FootEventKind::kStale, "no FootState for %.1f ms", static_cast<double>(f.age_us) * 1e-3);
    } else if (t.heard && !f.stale && t.stale) {
      emit(leg, FootEventKind::kRecovered, "FootState again");
    }
    t.stale = f.stale;
    check_heartbeat(leg, f, t);
    report_counters(leg, t, now_us);
    check_faults(leg, f, t, now_us);
    recommand_if_needed(leg, f, t, now_us);
  }
}

}  // namespace sf::host
