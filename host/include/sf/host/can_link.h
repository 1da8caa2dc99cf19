// One CAN FD link as the layers above see it: frames in, frames out, counters. Two
// implementations (SocketCAN on hardware, the bench's Unix-socket transport in simulation)
// hide behind this interface, so the foot driver and the controller never know which is used.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sf/can_frame.hpp"

namespace sf::host {

// The one frame type (sf/can_frame.hpp): Linux `struct canfd_frame` plus a time stamp (t_ns:
// the kernel receive time on SocketCAN, 0 when the link has none).
using CanFrame = sf::can::Frame;
constexpr uint8_t kCanFdFlagBrs = sf::can::kFlagBrs;
constexpr uint8_t kCanFdFlagEsi = sf::can::kFlagEsi;

// Thrown for a link that cannot be opened or has failed; the message names the link and the
// system error (e.g. EAFNOSUPPORT), so the daemon can print it as is.
class LinkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class RecvStatus {
  kFrame,       // a data frame is in `out`
  kTimeout,     // nothing arrived within the timeout
  kErrorFrame,  // the controller reported a bus error (counted; `out` holds the error frame)
  kClosed,      // the peer went away (bench transport)
};

struct LinkStats {
  uint64_t tx_frames = 0;
  uint64_t rx_frames = 0;
  uint64_t rx_error_frames = 0;  // SocketCAN error frames (CAN_ERR_FLAG)
  uint64_t rx_malformed = 0;     // packets of the wrong size / invalid length
  uint64_t tx_failures = 0;      // send() that did not put the frame on the link
  uint64_t bus_off_events = 0;
  uint64_t error_passive_events = 0;
};

// An acceptance filter: a frame passes when (id & mask) == (filter_id & mask).
struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0;
};

class CanLink {
 public:
  virtual ~CanLink() = default;
  // Returns false (and counts a tx failure) when the frame could not be queued; never blocks
  // longer than the kernel's socket send path.
  virtual bool send(const CanFrame &frame) = 0;
  // Waits up to timeout_ms (0 = poll, <0 = forever) for one frame.
  virtual RecvStatus receive(CanFrame &out, int timeout_ms) = 0;
  virtual const LinkStats &stats() const = 0;
  virtual std::string describe() const = 0;  // e.g. "socketcan:can0", "bench:/run/x/foot_bus.sock"
};

// SocketCAN raw CAN FD socket on a network interface (e.g. "can0"). Filters empty = accept
// every standard-ID frame. Throws LinkError (EAFNOSUPPORT when the kernel lacks AF_CAN,
// ENODEV for an unknown interface, ...).
std::unique_ptr<CanLink> open_socketcan(const std::string &interface_name, const std::vector<CanFilter> &filters = {});

// The HIL bench's bus: a Unix SOCK_SEQPACKET socket, one `struct canfd_frame` per packet.
// Throws LinkError when the socket cannot be reached.
std::unique_ptr<CanLink> open_bench(const std::string &socket_path);

}  // namespace sf::host
