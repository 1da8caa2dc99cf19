// SocketCAN implementation of CanLink: raw CAN_RAW socket with CAN FD frames, acceptance
// filters, error frames and kernel receive timestamps (SO_TIMESTAMP).
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "canfd_io.h"
#include "errno_name.h"
#include "sf/host/can_link.h"

namespace sf::host {
namespace {

class SocketCanLink final : public CanLink {
 public:
  SocketCanLink(const std::string &iface, const std::vector<CanFilter> &filters) : iface_(iface) {
    if (iface.empty() || iface.size() >= IFNAMSIZ) {
      throw LinkError("socketcan: interface name '" + iface + "' is empty or longer than " +
                      std::to_string(IFNAMSIZ - 1) + " characters");
    }
    fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (fd_ < 0) {
      const int err = errno;
      std::string hint = err == EAFNOSUPPORT ? " (this kernel has no AF_CAN support: load the can and can_raw "
                                               "modules, or use the bench transport)"
                                             : "";
      fail_errno("socket(AF_CAN, SOCK_RAW, CAN_RAW)", err, hint);
    }
    const int on = 1;
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
      fail_errno("setsockopt(CAN_RAW_FD_FRAMES)", errno, " (kernel without CAN FD support)");
    }
    std::vector<can_filter> kfilters;
    for (const CanFilter &f : filters) {
      // Standard frames only: the EFF and RTR bits are part of the mask so extended and
      // remote frames never pass.
      kfilters.push_back({f.id & CAN_SFF_MASK, (f.mask & CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG});
    }
    if (kfilters.empty()) kfilters.push_back({0, CAN_EFF_FLAG | CAN_RTR_FLAG});
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, kfilters.data(),
                     static_cast<socklen_t>(kfilters.size() * sizeof(can_filter))) < 0) {
      fail_errno("setsockopt(CAN_RAW_FILTER)", errno, "");
    }
    const can_err_mask_t err_mask = CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_PROT | CAN_ERR_TRX | CAN_ERR_ACK |
                                    CAN_ERR_BUSOFF | CAN_ERR_BUSERROR | CAN_ERR_RESTARTED;
    if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0) {
      fail_errno("setsockopt(CAN_RAW_ERR_FILTER)", errno, "");
    }
    if (::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof on) < 0) {
      fail_errno("setsockopt(SO_TIMESTAMP)", errno, "");
    }
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, iface.c_str(), IFNAMSIZ - 1);
    if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
      fail_errno("ioctl(SIOCGIFINDEX)", errno, " (no such CAN interface?)");
    }
    const int ifindex = ifr.ifr_ifindex;
    if (::ioctl(fd_, SIOCGIFMTU, &ifr) < 0) fail_errno("ioctl(SIOCGIFMTU)", errno, "");
    if (ifr.ifr_mtu != CANFD_MTU) {
      close_fd();
      throw LinkError("socketcan:" + iface_ + ": interface MTU is " + std::to_string(ifr.ifr_mtu) + ", not CANFD_MTU " +
                      std::to_string(CANFD_MTU) + " (bring it up with `fd on`)");
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifindex;
    if (::bind(fd_, reinterpret_cast<sockaddr *>(&addr), sizeof addr) < 0) {
      fail_errno("bind", errno, "");
    }
  }

  ~SocketCanLink() override { close_fd(); }

  bool send(const CanFrame &frame) override {
    canfd_frame k;
    if (!to_canfd_frame(frame, k)) {
      ++stats_.tx_failures;
      return false;
    }
    const ssize_t n = ::send(fd_, &k, CANFD_MTU, MSG_DONTWAIT);
    if (n != static_cast<ssize_t>(CANFD_MTU)) {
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
    iovec iov{&k, sizeof k};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
    if (n < 0) return errno == EAGAIN || errno == EINTR ? RecvStatus::kTimeout : RecvStatus::kClosed;
    if (n != static_cast<ssize_t>(CANFD_MTU) && n != static_cast<ssize_t>(CAN_MTU)) {
      ++stats_.rx_malformed;
      return RecvStatus::kTimeout;
    }
    out.t_ns = 0;
    for (cmsghdr *c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_TIMESTAMP) {
        timeval tv{};
        std::memcpy(&tv, CMSG_DATA(c), sizeof tv);
        out.t_ns = static_cast<uint64_t>(tv.tv_sec) * 1000000000ull + static_cast<uint64_t>(tv.tv_usec) * 1000ull;
      }
    }
    out.len = k.len > CANFD_MAX_DLEN ? CANFD_MAX_DLEN : k.len;
    // A classic frame (CAN_MTU) carries no FD flags.
    out.flags = n == static_cast<ssize_t>(CANFD_MTU) ? k.flags : 0;
    std::memcpy(out.data.data(), k.data, out.len);
    if (k.can_id & CAN_ERR_FLAG) {
      out.id = k.can_id & CAN_ERR_MASK;
      ++stats_.rx_error_frames;
      if (k.can_id & CAN_ERR_BUSOFF) ++stats_.bus_off_events;
      if ((k.can_id & CAN_ERR_CRTL) && (k.data[1] & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE))) {
        ++stats_.error_passive_events;
      }
      return RecvStatus::kErrorFrame;
    }
    out.id = k.can_id & CAN_SFF_MASK;
    ++stats_.rx_frames;
    return RecvStatus::kFrame;
  }

  const LinkStats &stats() const override { return stats_; }
  std::string describe() const override { return "socketcan:" + iface_; }

 private:
  [[noreturn]] void fail_errno(const char *what, int err, const std::string &hint) {
    close_fd();
    throw LinkError("socketcan:" + iface_ + ": " + what + " failed: " + errno_name(err) + " (" + std::strerror(err) +
                    ")" + hint);
  }
  void close_fd() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  std::string iface_;
  int fd_ = -1;
  LinkStats stats_;
};

}  // namespace

std::unique_ptr<CanLink> open_socketcan(const std::string &interface_name, const std::vector<CanFilter> &filters) {
  return std::make_unique<SocketCanLink>(interface_name, filters);
}

}  // namespace sf::host
