#include "sf/host/message_codec.h"

#include <cstring>

namespace sf::host {

bool FrameEncoder::encode(uint32_t id, const double *values, CanFrame &out) {
  if (id >= counter_.size()) return false;
  const int len = sf_frame_encode(id, values, counter_[id], out.data.data(), out.data.size());
  if (len < 0) return false;
  ++counter_[id];
  out.id = id;
  out.len = static_cast<uint8_t>(len);
  out.flags = proto::kFrameFlags;
  return true;
}

uint64_t DecodeCounters::total_errors() const {
  uint64_t n = 0;
  for (size_t i = 1; i < by_status.size(); ++i) n += by_status[i];
  return n;
}

FrameDecoder::FrameDecoder() { std::memset(&rx_, 0, sizeof rx_); }

sf_frame_status_t FrameDecoder::decode(const CanFrame &f, double *values) {
  const sf_msg_info_t *info = nullptr;
  size_t bad = 0;
  const sf_frame_status_t st = sf_frame_decode(&rx_, f.id, f.data.data(), f.len, &info, values, &bad);
  const size_t idx = static_cast<size_t>(st) < counters_.by_status.size() ? static_cast<size_t>(st) : 0;
  ++counters_.by_status[idx];
  return st;
}

uint32_t FrameDecoder::lost_frames(uint32_t id) const {
  for (size_t i = 0; i < SF_MSG_COUNT; ++i) {
    if (sf_msg_table[i].frame_id == id) return rx_.per_msg[i].lost_frames;
  }
  return 0;
}

}  // namespace sf::host
