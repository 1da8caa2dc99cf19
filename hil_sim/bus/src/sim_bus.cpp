#include "sf/bus/sim_bus.hpp"

#include <algorithm>
#include <stdexcept>

namespace sf::bus {

SimBus::SimBus(std::string name, BitRates rates, uint64_t seed)
    : name_(std::move(name)), rates_(rates), rng_state_(seed ^ 0x9E3779B97F4A7C15ull) {}

int SimBus::attach(const std::string &port_name) {
  ports_.push_back(Port{port_name, {}});
  return static_cast<int>(ports_.size()) - 1;
}

double SimBus::uniform() {
  // splitmix64: fixed, portable sequence for a given seed
  uint64_t z = (rng_state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

void SimBus::submit(int port, const Frame &frame) {
  if (port < 0 || port >= static_cast<int>(ports_.size()))
    throw std::invalid_argument(name_ + ": submit from unknown port");
  if (!valid_fd_length(frame.len))
    throw std::invalid_argument(name_ + ": frame 0x" + std::to_string(frame.id) + " has length " +
                                std::to_string(frame.len) + ", not a CAN FD length");
  if (frame.id > 0x7FF) throw std::invalid_argument(name_ + ": ID beyond 11 bits");
  pending_.push_back(Pending{frame, port, seq_++});
}

void SimBus::account_busy(uint64_t start_ns, uint64_t end_ns) {
  stats_.busy_ns += end_ns - start_ns;
  // 100 ms windows on the virtual clock; a frame is booked into the window it ends in
  while (end_ns >= stats_.window_start_ns + kLoadWindowNs) {
    stats_.max_window_load =
        std::max(stats_.max_window_load, static_cast<double>(stats_.window_busy_ns) / kLoadWindowNs);
    stats_.window_start_ns += kLoadWindowNs;
    stats_.window_busy_ns = 0;
  }
  stats_.window_busy_ns += end_ns - start_ns;
}

bool SimBus::exempt(uint32_t id) const { return std::find(exempt_.begin(), exempt_.end(), id) != exempt_.end(); }

bool SimBus::bus_off_at(uint64_t t_ns) const {
  for (const Fault &fault : faults_) {
    if (fault.kind == FaultKind::bus_off && t_ns >= fault.start_ns && t_ns < fault.end_ns) return true;
  }
  return false;
}

void SimBus::deliver(const Frame &f, int from_port) {
  for (size_t q = 0; q < ports_.size(); ++q)
    if (static_cast<int>(q) != from_port) ports_[q].rx.push_back(f);
  if (tap_) tap_(f);
}

void SimBus::release_delayed(uint64_t now_ns) {
  while (!delayed_.empty() && delayed_.front().release_ns <= now_ns) {
    Frame f = delayed_.front().frame;
    f.t_ns = delayed_.front().release_ns;
    const int port = delayed_.front().port;
    delayed_.pop_front();
    deliver(f, port);
  }
}

void SimBus::finish(const Pending &p, uint64_t start_ns, uint64_t end_ns, unsigned stuff_bits) {
  account_busy(start_ns, end_ns);
  Frame f = p.frame;
  f.t_ns = end_ns;
  ++stats_.frames;
  ++stats_.frames_per_id[f.id];
  stats_.stuff_bits += stuff_bits;
  const bool faultable = !exempt(f.id);
  for (Fault &fault : faults_) {
    if (!faultable || fault.kind == FaultKind::bus_off || fault.hits >= fault.max_frames) continue;
    if ((f.id & fault.id_mask) != (fault.id & fault.id_mask)) continue;
    if (end_ns < fault.start_ns || end_ns >= fault.end_ns) continue;
    if (uniform() >= fault.probability) continue;
    ++fault.hits;
    if (fault.kind == FaultKind::drop) {
      ++stats_.dropped;
      return;
    }
    if (fault.kind == FaultKind::delay) {
      ++stats_.delayed;
      const uint64_t release = end_ns + fault.delay_ns;
      auto at = std::upper_bound(delayed_.begin(), delayed_.end(), release,
                                 [](uint64_t r, const Delayed &d) { return r < d.release_ns; });
      delayed_.insert(at, Delayed{f, p.port, release});
      return;
    }
    if (f.len > 0) {
      const unsigned bit = static_cast<unsigned>(uniform() * 8.0 * f.len);
      f.data[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
      ++stats_.corrupted;
    }
  }
  deliver(f, p.port);
}

void SimBus::advance_to(uint64_t now_ns) {
  for (;;) {
    release_delayed(std::min(now_ns, on_wire_ ? on_wire_end_ns_ : now_ns));
    if (on_wire_) {
      if (on_wire_end_ns_ > now_ns) break;  // still on the wire: delivered by a later call
      wire_free_ns_ = on_wire_end_ns_;
      const Pending p = *on_wire_;
      on_wire_.reset();
      finish(p, on_wire_start_ns_, wire_free_ns_, on_wire_stuff_bits_);
      continue;
    }
    if (pending_.empty()) break;
    // The wire is free at wire_free_ns_; the next frame starts when one is ready.
    uint64_t earliest = UINT64_MAX;
    for (const Pending &p : pending_) earliest = std::min(earliest, p.frame.t_ns);
    const uint64_t start = std::max(wire_free_ns_, earliest);
    if (start > now_ns) break;
    if (bus_off_at(start)) {
      // Bus-off: every frame ready now is lost; the exempt handshake frames still pass.
      bool exempt_ready = false;
      for (auto it = pending_.begin(); it != pending_.end();) {
        if (it->frame.t_ns > start) {
          ++it;
        } else if (exempt(it->frame.id)) {
          exempt_ready = true;
          ++it;
        } else {
          ++stats_.bus_off_lost;
          it = pending_.erase(it);
        }
      }
      if (!exempt_ready) continue;
    }
    // Arbitration among every frame ready at the start: lowest ID, then first submitted.
    // The winner is committed to the wire, so frames submitted later cannot overtake it.
    auto winner = pending_.end();
    for (auto it = pending_.begin(); it != pending_.end(); ++it) {
      if (it->frame.t_ns > start) continue;
      if (winner == pending_.end() || it->frame.id < winner->frame.id ||
          (it->frame.id == winner->frame.id && it->seq < winner->seq))
        winner = it;
    }
    const FrameTiming timing = frame_timing(winner->frame, rates_);
    on_wire_ = *winner;
    on_wire_start_ns_ = start;
    on_wire_end_ns_ = start + timing.duration_ns;
    on_wire_stuff_bits_ = timing.stuff_bits;
    pending_.erase(winner);
  }
  release_delayed(now_ns);
  now_ns_ = std::max(now_ns_, now_ns);
}

bool SimBus::receive(int port, Frame &frame) {
  auto &rx = ports_.at(port).rx;
  if (rx.empty()) return false;
  frame = rx.front();
  rx.pop_front();
  return true;
}

double SimBus::load(uint64_t over_ns) const {
  return over_ns == 0 ? 0.0 : static_cast<double>(stats_.busy_ns) / static_cast<double>(over_ns);
}

}  // namespace sf::bus
