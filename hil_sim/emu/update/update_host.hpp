// A host that updates one emulated foot over its FDCAN, the way tools/sf_update does on a real
// bus (protocol/README.md, FwUpdate*): begin, chunks with two in flight resent from the foot's
// NextOffset, commit, install, the new image's heartbeat, confirm. It drives the foot's
// virtual clock itself (1 ms steps), so a run is deterministic. Used by the power-cut sweep
// (update_sweep.cpp); tools/sf_update is the user's tool.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sf/emu/foot_mcu.hpp"
#include "sf/protocol.hpp"

extern "C" {
#include "sf/frame.h"
}

namespace sf::emu::update {

struct Heartbeat {
  bool seen = false;
  uint32_t version = 0, build_id = 0;
  int phase = -1;  // ImagePhase: 0 idle, 2 trial, 3 confirmed, 5 reverted ...
  double t_s = 0;
};

enum class Result { ok, refused, no_answer, not_up };
const char *result_name(Result r);

class UpdateHost {
 public:
  explicit UpdateHost(FootMcu &mcu);
  // Called after every 1 ms step (the sweep restores a cut power there).
  std::function<void(UpdateHost &)> on_step;

  void step_ms(uint32_t ms = 1);
  double now_s() const { return static_cast<double>(t_ns_) * 1e-9; }
  const Heartbeat &heartbeat() const { return hb_; }
  // Waits up to timeout_s for a heartbeat sent after now that satisfies pred.
  bool wait_heartbeat(double timeout_s, const std::function<bool(const Heartbeat &)> &pred);
  void confirm();
  // The whole update of image (application bytes from the slot's start, build ID build_id);
  // with confirm false it ends when the new image runs on trial (not confirmed).
  Result update(const std::vector<uint8_t> &image, uint32_t build_id, bool confirm = true);
  uint32_t last_error() const { return last_error_; }
  const char *stage() const { return stage_; }  // where the last update() was

 private:
  struct Status {
    int state = -1;
    uint32_t next_offset = 0, error = 0;
    uint64_t seq = 0;
  };
  void send(uint32_t id, const double *values);  // physical values, DBC order
  void send_chunk(uint32_t offset, const uint8_t *data, uint8_t len);
  void control(sf::proto::FwOp op, uint32_t size = 0, uint32_t crc = 0);
  bool wait_status(double timeout_s, const std::function<bool(const Status &)> &pred);
  void receive();

  FootMcu &mcu_;
  uint64_t t_ns_ = 0;
  uint8_t counters_[0x800] = {};
  sf_frame_rx_t rx_{};
  Heartbeat hb_;
  uint64_t hb_seq_ = 0;
  Status st_;
  uint32_t last_error_ = 0;
  const char *stage_ = "";
};

}  // namespace sf::emu::update
