// One CAN FD frame on a simulated bus, and the frame length rules of ISO 11898-1 (FD).
#pragma once

#include <array>
#include <cstdint>

namespace sf::bus {

constexpr uint8_t kFlagBrs = 0x01;  // bit-rate switch (as Linux CANFD_BRS)
constexpr uint8_t kFlagEsi = 0x02;  // error state indicator (as Linux CANFD_ESI)

struct Frame {
  uint32_t id = 0;  // 11-bit standard identifier
  uint8_t len = 0;  // payload bytes, a CAN FD length
  uint8_t flags = kFlagBrs;
  std::array<uint8_t, 64> data{};
  uint64_t t_ns = 0;  // submit: earliest start; delivered: end of frame on the bus
};

// true for 0..8, 12, 16, 20, 24, 32, 48, 64
bool valid_fd_length(unsigned len);
// DLC code (0..15) of a valid FD length
unsigned fd_dlc(unsigned len);

}  // namespace sf::bus
