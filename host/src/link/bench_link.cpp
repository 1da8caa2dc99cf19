// The HIL bench's transport: one Unix SOCK_SEQPACKET connection per simulated bus, each packet
// one Linux `struct canfd_frame` (72 bytes). The bench is the listener and the time master;
// this side only connects, sends and receives.
#include <linux/can.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "canfd_io.h"
#include "errno_name.h"
#include "sf/host/can_link.h"

namespace sf::host {
namespace {

static_assert(sizeof(canfd_frame) == 72, "bench packets are struct canfd_frame");

class BenchLink final : public CanLink {
 public:
  explicit BenchLink(const std::string &path) : path_(path) {
    sockaddr_un addr{};
    if (path.empty() || path.size() >= sizeof addr.sun_path) {
      throw LinkError("bench:" + path + ": socket path is empty or longer than " +
                      std::to_string(sizeof addr.sun_path - 1) + " characters");
    }
    fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    if (fd_ < 0) fail("socket(AF_UNIX, SOCK_SEQPACKET)", errno);
    addr.sun_family = AF_UNIX;
    std::memcpy(addr.sun_path, path.c_str(), path.size());
    if (::connect(fd_, reinterpret_cast<sockaddr *>(&addr), sizeof addr) < 0) {
      fail("connect", errno);
    }
  }
  ~BenchLink() override {
    if (fd_ >= 0) ::close(fd_);
  }

  bool send(const CanFrame &frame) override {
    canfd_frame k;
    if (!to_canfd_frame(frame, k)) {
      ++stats_.tx_failures;
      return false;
    }
    // Blocking send: the bench drains its sockets every tick, and a dropped command would be
    // a silent divergence from the lockstep schedule.
    const ssize_t n = ::send(fd_, &k, sizeof k, MSG_NOSIGNAL);
    if (n != static_cast<ssize_t>(sizeof k)) {
      ++stats_.tx_failures;
      return false;
    }
    ++stats_.tx_frames;
    return true;
  }

  RecvStatus receive(CanFrame &out, int timeout_ms) override {
    const RecvStatus ready = wait_readable(fd_, timeout_ms);
    if (ready != RecvStatus::kFrame) return ready;
    canfd_frame k{};
    const ssize_t n = ::recv(fd_, &k, sizeof k, MSG_DONTWAIT | MSG_TRUNC);
    if (n == 0) return RecvStatus::kClosed;
    if (n < 0) return errno == EAGAIN || errno == EINTR ? RecvStatus::kTimeout : RecvStatus::kClosed;
    if (n != static_cast<ssize_t>(sizeof k) || k.len > CANFD_MAX_DLEN) {
      ++stats_.rx_malformed;
      return RecvStatus::kTimeout;
    }
    out.id = k.can_id & CAN_SFF_MASK;
    out.len = k.len;
    out.flags = k.flags;
    std::memcpy(out.data.data(), k.data, k.len);
    out.t_ns = 0;  // the bench's clock is virtual: time comes from LockstepSync
    ++stats_.rx_frames;
    return RecvStatus::kFrame;
  }

  const LinkStats &stats() const override { return stats_; }
  std::string describe() const override { return "bench:" + path_; }

 private:
  [[noreturn]] void fail(const char *what, int err) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw LinkError("bench:" + path_ + ": " + what + " failed: " + errno_name(err) + " (" + std::strerror(err) + ")" +
                    (err == ENOENT || err == ECONNREFUSED ? " (is the bench running?)" : ""));
  }

  std::string path_;
  int fd_ = -1;
  LinkStats stats_;
};

}  // namespace

std::unique_ptr<CanLink> open_bench(const std::string &socket_path) { return std::make_unique<BenchLink>(socket_path); }

}  // namespace sf::host
