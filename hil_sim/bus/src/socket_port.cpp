#include "sf/bus/socket_port.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sf::bus {
namespace {

static_assert(sizeof(canfd_frame) == 72, "struct canfd_frame is 72 bytes");

std::runtime_error sys_error(const std::string &what) { return std::runtime_error(what + ": " + std::strerror(errno)); }

}  // namespace

SocketPort::SocketPort(SimBus &bus, const std::string &path) : bus_(bus), path_(path) {
  sockaddr_un addr{};
  if (path.size() >= sizeof addr.sun_path) throw std::runtime_error("socket path too long (max 107 bytes): " + path);
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  listen_fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw sys_error("socket(AF_UNIX, SOCK_SEQPACKET)");
  ::unlink(path.c_str());  // a stale socket of an earlier run
  if (::bind(listen_fd_, reinterpret_cast<sockaddr *>(&addr), sizeof addr) != 0) throw sys_error("bind " + path);
  if (::listen(listen_fd_, 8) != 0) throw sys_error("listen " + path);
}

SocketPort::~SocketPort() {
  for (Client &c : clients_)
    if (c.open) ::close(c.fd);
  if (listen_fd_ >= 0) ::close(listen_fd_);
  ::unlink(path_.c_str());
}

size_t SocketPort::clients() const {
  size_t n = 0;
  for (const Client &c : clients_) n += c.open ? 1 : 0;
  return n;
}

void SocketPort::accept_new() {
  // Called every physics step: a readiness check is a cheap syscall, while accept4 on an
  // empty queue allocates and frees a socket before it says EAGAIN (was ~5 % of a run).
  pollfd ready{listen_fd_, POLLIN, 0};
  if (::poll(&ready, 1, 0) <= 0 || !(ready.revents & POLLIN)) return;
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    const int port = bus_.attach("socket" + std::to_string(clients_.size()));
    clients_.push_back(Client{fd, port, true});
  }
}

bool SocketPort::read_client(Client &c, uint64_t t_ns, const std::function<bool(const Frame &)> &until, size_t &count) {
  bool hit = false;
  for (;;) {
    canfd_frame raw{};
    // MSG_TRUNC: the packet's real size, so an oversize packet is refused, not cut to fit.
    const ssize_t n = ::recv(c.fd, &raw, sizeof raw, MSG_DONTWAIT | MSG_TRUNC);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
      ::close(c.fd);
      c.open = false;  // peer closed; its bus port stays, unused
      return hit;
    }
    if (n < 0) return hit;
    Frame f;
    f.id = raw.can_id & CAN_SFF_MASK;
    f.len = raw.len;
    f.flags = raw.flags & (kFlagBrs | kFlagEsi);
    f.t_ns = t_ns;
    if (n != static_cast<ssize_t>(sizeof raw) || (raw.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) ||
        !valid_fd_length(raw.len)) {
      if (rejected_++ == 0)
        std::fprintf(stderr,
                     "%s: rejected a packet of %zd bytes (want a 72-byte canfd_frame "
                     "with an 11-bit ID and a CAN FD length)\n",
                     path_.c_str(), n);
      continue;
    }
    if (one_sender_) {
      if (sender_fd_ < 0) sender_fd_ = c.fd;
      if (c.fd != sender_fd_) {
        if (foreign_++ == 0)
          std::fprintf(stderr, "%s: ignoring frames from a second client (only the host's count)\n", path_.c_str());
        continue;
      }
    }
    std::memcpy(f.data.data(), raw.data, f.len);
    bus_.submit(c.port, f);
    ++count;
    if (until && until(f)) hit = true;
  }
}

size_t SocketPort::poll(uint64_t t_ns, const std::function<void(const Frame &)> &on_frame) {
  accept_new();
  size_t count = 0;
  const std::function<bool(const Frame &)> each = [&](const Frame &f) {
    if (on_frame) on_frame(f);
    return false;
  };
  for (Client &c : clients_)
    if (c.open) read_client(c, t_ns, each, count);
  return count;
}

bool SocketPort::wait_for(uint64_t t_ns, int timeout_ms, const std::function<bool(const Frame &)> &until) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    accept_new();
    size_t count = 0;
    bool hit = false;
    // Clients in connection order, frames in arrival order: deterministic for one writer.
    for (Client &c : clients_)
      if (c.open && read_client(c, t_ns, until, count)) hit = true;
    if (hit) return true;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    std::vector<pollfd> fds{{listen_fd_, POLLIN, 0}};
    for (const Client &c : clients_)
      if (c.open) fds.push_back({c.fd, POLLIN, 0});
    ::poll(fds.data(), fds.size(), static_cast<int>(std::min<long long>(left, 100)));
  }
}

bool SocketPort::wait_for_client(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    accept_new();
    if (clients() > 0) return true;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    pollfd fd{listen_fd_, POLLIN, 0};
    ::poll(&fd, 1, static_cast<int>(std::min<long long>(left, 100)));
  }
}

void SocketPort::forward() {
  for (Client &c : clients_) {
    Frame f;
    while (bus_.receive(c.port, f)) {
      if (!c.open) continue;  // drain the port of a closed client
      canfd_frame raw{};
      raw.can_id = f.id;
      raw.len = f.len;
      raw.flags = f.flags;
      std::memcpy(raw.data, f.data.data(), f.len);
      if (::send(c.fd, &raw, sizeof raw, MSG_DONTWAIT | MSG_NOSIGNAL) != sizeof raw) {
        if (errno == EAGAIN || errno == EWOULDBLOCK) {
          ++overflow_;  // a client that does not read: it loses frames, the bench goes on
        } else {
          ::close(c.fd);
          c.open = false;
        }
      }
    }
  }
}

}  // namespace sf::bus
