// A minimal stand-in for the bench's listening side of one bus (Unix SOCK_SEQPACKET, one
// struct canfd_frame per packet), so link and driver tests run the real BenchLink.
#pragma once

#include <gtest/gtest.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace sf::host::test {

class BenchServer {
 public:
  // In `dir` (a fresh temporary folder, removed afterwards, when empty).
  explicit BenchServer(const std::string &dir = "", const std::string &name = "foot_bus.sock") {
    if (dir.empty()) {
      char dir_template[] = "/tmp/sf_link_test_XXXXXX";
      dir_ = ::mkdtemp(dir_template);
      owns_dir_ = true;
    } else {
      dir_ = dir;
    }
    path_ = dir_ + "/" + name;
    listen_fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof addr.sun_path - 1);
    EXPECT_EQ(::bind(listen_fd_, reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
    EXPECT_EQ(::listen(listen_fd_, 4), 0);
  }
  ~BenchServer() {
    if (conn_fd_ >= 0) ::close(conn_fd_);
    ::close(listen_fd_);
    ::unlink(path_.c_str());
    if (owns_dir_) ::rmdir(dir_.c_str());
  }
  void accept_client() { conn_fd_ = ::accept(listen_fd_, nullptr, nullptr); }
  void close_client() {
    ::close(conn_fd_);
    conn_fd_ = -1;
  }
  int conn() const { return conn_fd_; }
  const std::string &path() const { return path_; }
  const std::string &dir() const { return dir_; }
  void send_frame(uint32_t id, const uint8_t *data, uint8_t len) {
    canfd_frame k{};
    k.can_id = id;
    k.len = len;
    std::memcpy(k.data, data, len);
    ASSERT_EQ(::send(conn_fd_, &k, sizeof k, 0), static_cast<ssize_t>(sizeof k));
  }
  // Waits up to timeout_ms for one frame from the client; false on timeout.
  // timeout_ms 0: only what is already waiting.
  bool recv_frame(canfd_frame &k, int timeout_ms = 1000) {
    if (timeout_ms == 0) return ::recv(conn_fd_, &k, sizeof k, MSG_DONTWAIT) == static_cast<ssize_t>(sizeof k);
    timeval tv{timeout_ms / 1000, (timeout_ms % 1000) * 1000};
    ::setsockopt(conn_fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    return ::recv(conn_fd_, &k, sizeof k, 0) == static_cast<ssize_t>(sizeof k);
  }

 private:
  std::string dir_, path_;
  bool owns_dir_ = false;
  int listen_fd_ = -1, conn_fd_ = -1;
};

}  // namespace sf::host::test
