// Frames of the generated protocol codecs (protocol/, target sf_protocol): decoded with the E2E
// and range checks of sf_frame_decode() and encoded with sf_frame_encode() plus a rolling
// counter per ID. The values are in DBC order; the typed messages of sf/protocol.hpp
// (sf::proto::FootState::from_values(), ...) read and write them.
#pragma once

#include <array>
#include <cstdint>

#include "sf/frame.h"
#include "sf/host/can_link.h"
#include "sf/protocol.hpp"

namespace sf::host {

// Per-ID rolling counters of one transmitter.
class FrameEncoder {
 public:
  // Packs `values` (DBC order) into `out` with the next counter of that ID; false for an ID
  // the DBC does not know.
  bool encode(uint32_t id, const double *values, CanFrame &out);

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
  sf_frame_status_t decode(const CanFrame &f, double *values);
  const DecodeCounters &counters() const { return counters_; }
  uint32_t lost_frames(uint32_t id) const;

 private:
  sf_frame_rx_t rx_;
  DecodeCounters counters_;
};

}  // namespace sf::host
