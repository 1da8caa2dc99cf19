#include "codec.hpp"

#include <array>
#include <cstring>
#include <vector>


namespace sf::bench {
namespace {

const sf_msg_info_t& info_of(uint32_t id) {
  const sf_msg_info_t* info = sf_msg_find(id);
  if (!info) throw std::invalid_argument("codec: ID 0x" + std::to_string(id) + " not in the DBC");
  return *info;
}

}  // namespace

sf::bus::Frame Codec::encode(uint32_t id, const std::map<std::string, double>& values,
                             uint64_t t_ns) {
  const sf_msg_info_t& info = info_of(id);
  std::vector<double> phys(SF_MSG_MAX_SIGNALS, 0.0);
  size_t used = 0;
  for (unsigned i = 0; i < info.signal_count; ++i) {
    auto it = values.find(info.signals[i].name);
    if (it != values.end()) {
      phys[i] = it->second;
      ++used;
    }
  }
  if (used != values.size())
    throw std::invalid_argument(std::string("codec: a signal name is not in ") + info.name);
  sf::bus::Frame f;
  f.id = id;
  f.t_ns = t_ns;
  const int len = sf_frame_encode(id, phys.data(), tx_counter_[id]++, f.data.data(), f.data.size());
  if (len < 0) throw std::runtime_error(std::string("codec: cannot encode ") + info.name);
  f.len = static_cast<uint8_t>(len);
  return f;
}

bool Codec::decode(const sf::bus::Frame& frame, std::map<std::string, double>& values,
                   std::string& status) {
  const sf_msg_info_t* info = nullptr;
  std::array<double, SF_MSG_MAX_SIGNALS> phys{};
  const sf_frame_status_t st =
      sf_frame_decode(&rx_, frame.id, frame.data.data(), frame.len, &info, phys.data(), nullptr);
  status = sf_frame_status_name(st);
  if (st != SF_FRAME_OK) return false;
  values.clear();
  for (unsigned i = 0; i < info->signal_count; ++i) values[info->signals[i].name] = phys[i];
  return true;
}

}  // namespace sf::bench
