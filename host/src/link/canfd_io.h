// What both Linux links (SocketCAN, bench Unix socket) do alike with a `struct canfd_frame`:
// validate and pack an outgoing frame, and wait until the socket is readable.
#pragma once

#include <linux/can.h>
#include <poll.h>

#include <cerrno>
#include <cstring>

#include "sf/host/can_link.h"

namespace sf::host {

// Packs `frame` into the kernel layout; false for a length beyond CAN FD or an ID that is
// not an 11-bit standard identifier (the protocol uses only those).
inline bool to_canfd_frame(const CanFrame &frame, canfd_frame &k) {
  if (frame.len > CANFD_MAX_DLEN || frame.id > CAN_SFF_MASK) return false;
  k = canfd_frame{};
  k.can_id = frame.id;
  k.len = frame.len;
  k.flags = frame.flags;
  std::memcpy(k.data, frame.data.data(), frame.len);
  return true;
}

// Waits up to timeout_ms for fd to become readable: kFrame when it is (read it next),
// kTimeout when not (or on EINTR), kClosed on any other poll error.
inline RecvStatus wait_readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  const int r = ::poll(&p, 1, timeout_ms);
  if (r > 0) return RecvStatus::kFrame;
  if (r == 0) return RecvStatus::kTimeout;
  return errno == EINTR ? RecvStatus::kTimeout : RecvStatus::kClosed;
}

}  // namespace sf::host
