// The one C++ CAN FD frame type, shared by the emulated MCUs (FDCAN model), the simulated
// buses, the bench and the host daemon; it mirrors Linux `struct canfd_frame` plus a time
// stamp. The firmware keeps its C struct (foot_can_frame) at its HAL boundary.
#pragma once

#include <array>
#include <cstdint>

namespace sf::can {

// Flag bits of `flags`, as Linux CANFD_BRS / CANFD_ESI / CANFD_FDF.
inline constexpr uint8_t kFlagBrs = 0x01;  // bit-rate switch: the data phase at the data bit rate
inline constexpr uint8_t kFlagEsi = 0x02;  // error state indicator (the sender is error passive)
inline constexpr uint8_t kFlagFdf = 0x04;  // an FD frame (the emulated FDCAN's FDF bit)

struct Frame {
  uint32_t id = 0;           // 11-bit standard identifier (no EFF/RTR/ERR flag bits)
  uint8_t len = 0;           // payload bytes, a CAN FD length (0..8, 12, 16, 20, 24, 32, 48, 64)
  uint8_t flags = kFlagBrs;  // kFlag* bits; every frame of the protocol has BRS
  std::array<uint8_t, 64> data{};
  uint64_t t_ns = 0;  // bus: submit = earliest start, delivered = end of frame; SocketCAN:
                      // kernel receive time (0 when the link has none)
};

}  // namespace sf::can
