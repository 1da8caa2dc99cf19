#include "sf/host/message_codec.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace sf::host {

MessageCodec::MessageCodec(uint32_t id, std::initializer_list<const char*> signal_names)
    : info_(sf_msg_find(id)) {
  if (info_ == nullptr) throw std::logic_error("protocol: no message with ID " + std::to_string(id));
  size_t k = 0;
  for (const char* name : signal_names) {
    int found = -1;
    for (int i = 0; i < info_->signal_count; ++i) {
      if (std::strcmp(info_->signals[i].name, name) == 0) found = i;
    }
    if (found < 0) {
      throw std::logic_error(std::string("protocol: message ") + info_->name + " has no signal " + name);
    }
    index_.at(k++) = found;
  }
}

bool FrameEncoder::encode(uint32_t id, const double* values, CanFrame& out) {
  if (id >= counter_.size()) return false;
  const int len = sf_frame_encode(id, values, counter_[id], out.data.data(), out.data.size());
  if (len < 0) return false;
  ++counter_[id];
  out.id = id;
  out.len = static_cast<uint8_t>(len);
  out.flags = kCanFdFlagBrs;
  return true;
}

uint64_t DecodeCounters::total_errors() const {
  uint64_t n = 0;
  for (size_t i = 1; i < by_status.size(); ++i) n += by_status[i];
  return n;
}

FrameDecoder::FrameDecoder() { std::memset(&rx_, 0, sizeof rx_); }

sf_frame_status_t FrameDecoder::decode(const CanFrame& f, double* values) {
  const sf_msg_info_t* info = nullptr;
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
