// Robot-bus frames of the typed protocol messages (sf/protocol.hpp, generated from
// protocol/sf_protocol.yaml) over sf_frame_encode / sf_frame_decode: the generated codec plus
// the E2E counter and CRC and the range check.
#pragma once

#include <array>
#include <cstdint>
#include <map>

#include "sf/bus/frame.hpp"
#include "sf/frame.h"
#include "sf/protocol.hpp"

namespace sf::bench {

class Codec {
 public:
  using Values = std::array<double, SF_MSG_MAX_SIGNALS>;  // physical values, DBC order

  // Encodes a typed message (sf::proto::JointState, ...) under `id` into a protected frame,
  // counting per ID. Throws std::invalid_argument for an ID the protocol does not know.
  template <typename Msg>
  sf::bus::Frame encode(uint32_t id, const Msg &msg, uint64_t t_ns) {
    Values v{};
    msg.to_values(v.data());
    return encode_values(id, v, t_ns);
  }
  // Decodes a frame with CRC, counter and range checks into `values` (read them with
  // sf::proto::<Msg>::from_values); false, with the status name, if it is bad.
  bool decode(const sf::bus::Frame &frame, Values &values, const char *&status);

 private:
  sf::bus::Frame encode_values(uint32_t id, const Values &values, uint64_t t_ns);
  std::map<uint32_t, uint8_t> tx_counter_;
  sf_frame_rx_t rx_{};  // E2E receiver state of every message
};

}  // namespace sf::bench
