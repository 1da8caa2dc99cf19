// C++ view of the generated protocol codecs (protocol/, target sf_protocol): named signals
// resolved to their DBC positions once, frames decoded with the E2E and range checks of
// sf_frame_decode() and encoded with sf_frame_encode() plus a rolling counter per ID.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>

#include "sf/frame.h"
#include "sf/host/can_link.h"

namespace sf::host {

class MessageCodec {
 public:
  // Throws std::logic_error naming the message or signal when the DBC lacks it (a build
  // against a different DBC), so a mismatch fails at start-up, not in the loop.
  MessageCodec(uint32_t id, std::initializer_list<const char*> signal_names);
  uint32_t id() const { return info_->frame_id; }
  int length() const { return info_->length; }
  double get(const double* values, int k) const { return values[index_[static_cast<size_t>(k)]]; }
  void set(double* values, int k, double v) const { values[index_[static_cast<size_t>(k)]] = v; }

 private:
  const sf_msg_info_t* info_;
  std::array<int, SF_MSG_MAX_SIGNALS> index_{};
};

// Per-ID rolling counters of one transmitter.
class FrameEncoder {
 public:
  // Packs `values` (DBC order) into `out` with the next counter of that ID; false for an ID
  // the DBC does not know.
  bool encode(uint32_t id, const double* values, CanFrame& out);

 private:
  std::array<uint8_t, 0x800> counter_{};
};

// Receiver side: E2E/range-checked decode, counting each failure kind.
struct DecodeCounters {
  std::array<uint64_t, 7> by_status{};  // index = sf_frame_status_t
  uint64_t total_errors() const;
};

class FrameDecoder {
 public:
  FrameDecoder();
  sf_frame_status_t decode(const CanFrame& f, double* values);
  const DecodeCounters& counters() const { return counters_; }
  uint32_t lost_frames(uint32_t id) const;

 private:
  sf_frame_rx_t rx_;
  DecodeCounters counters_;
};

}  // namespace sf::host
