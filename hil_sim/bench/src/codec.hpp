// Robot-bus frames by signal name, over the codecs generated from protocol/foot_bus.dbc
// (sf_frame_encode / sf_frame_decode: cantools pack/unpack + E2E counter and CRC).
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "sf/bus/frame.hpp"
#include "sf/frame.h"

namespace sf::bench {

class Codec {
 public:
  // Encodes the named physical values (others 0) into a protected frame, counting per ID.
  sf::bus::Frame encode(uint32_t id, const std::map<std::string, double>& values, uint64_t t_ns);
  // Decodes a frame with CRC, counter and range checks; false (and why) if it is bad.
  bool decode(const sf::bus::Frame& frame, std::map<std::string, double>& values,
              std::string& status);

 private:
  std::map<uint32_t, uint8_t> tx_counter_;
  sf_frame_rx_t rx_{};  // E2E receiver state of every message
};

}  // namespace sf::bench
