#include "codec.hpp"

#include <stdexcept>
#include <string>

namespace sf::bench {

sf::bus::Frame Codec::encode_values(uint32_t id, const Values &values, uint64_t t_ns) {
  const sf_msg_info_t *info = sf_msg_find(id);
  if (!info) throw std::invalid_argument("codec: ID 0x" + std::to_string(id) + " is not in the protocol");
  sf::bus::Frame f;
  f.id = id;
  f.t_ns = t_ns;
  f.flags = sf::proto::kFrameFlags;
  const int len = sf_frame_encode(id, values.data(), tx_counter_[id]++, f.data.data(), f.data.size());
  if (len < 0) throw std::runtime_error(std::string("codec: cannot encode ") + info->name);
  f.len = static_cast<uint8_t>(len);
  return f;
}

bool Codec::decode(const sf::bus::Frame &frame, Values &values, const char *&status) {
  const sf_frame_status_t st =
      sf_frame_decode(&rx_, frame.id, frame.data.data(), frame.len, nullptr, values.data(), nullptr);
  status = sf_frame_status_name(st);
  return st == SF_FRAME_OK;
}

}  // namespace sf::bench
