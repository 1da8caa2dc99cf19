#include <gtest/gtest.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <string>

#include "sf/bus/socket_port.hpp"

namespace sf::bus {
namespace {

int connect_to(const std::string &path) {
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof addr.sun_path - 1);
  EXPECT_EQ(::connect(fd, reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
  return fd;
}

TEST(SocketPort, ClientFramesGoOnTheBusAndBusFramesReachOtherClients) {
  const std::string path = "/tmp/sf_test_bus_" + std::to_string(::getpid()) + ".sock";
  SimBus bus("robot", BitRates{}, 1);
  const int bench = bus.attach("bench");
  SocketPort port(bus, path);
  const int a = connect_to(path), b = connect_to(path);
  ASSERT_TRUE(port.wait_for_client(1000));

  canfd_frame out{};
  out.can_id = 0x201;
  out.len = 8;
  out.flags = CANFD_BRS;
  out.data[3] = 42;
  ASSERT_EQ(::send(a, &out, sizeof out, 0), static_cast<ssize_t>(sizeof out));
  const bool seen = port.wait_for(5'000'000, 1000, [](const Frame &f) { return f.id == 0x201; });
  ASSERT_TRUE(seen);
  EXPECT_EQ(port.clients(), 2u);
  bus.advance_to(10'000'000);
  Frame f;
  ASSERT_TRUE(bus.receive(bench, f));
  EXPECT_EQ(f.id, 0x201u);
  EXPECT_EQ(f.data[3], 42);
  EXPECT_GT(f.t_ns, 5'000'000u);  // submitted at the bench's time, then on the wire
  port.forward();
  canfd_frame in{};
  ASSERT_EQ(::recv(b, &in, sizeof in, 0), static_cast<ssize_t>(sizeof in));
  EXPECT_EQ(in.can_id, 0x201u);
  EXPECT_EQ(in.data[3], 42);
  // the sender does not get its own frame back
  EXPECT_LT(::recv(a, &in, sizeof in, MSG_DONTWAIT), 0);
  ::close(a);
  ::close(b);
}

TEST(SocketPort, RejectsPacketsThatAreNotCanFdFrames) {
  const std::string path = "/tmp/sf_test_bus_rej_" + std::to_string(::getpid()) + ".sock";
  SimBus bus("robot", BitRates{}, 1);
  SocketPort port(bus, path);
  const int a = connect_to(path);
  const char junk[5] = {1, 2, 3, 4, 5};
  ASSERT_EQ(::send(a, junk, sizeof junk, 0), 5);
  EXPECT_FALSE(port.wait_for(0, 200, [](const Frame &) { return true; }));
  EXPECT_EQ(port.rejected_frames(), 1u);
  ::close(a);
}

TEST(SocketPort, RefusesOversizePacketsInsteadOfCuttingThem) {
  const std::string path = "/tmp/sf_test_bus_big_" + std::to_string(::getpid()) + ".sock";
  SimBus bus("robot", BitRates{}, 1);
  SocketPort port(bus, path);
  const int a = connect_to(path);
  unsigned char big[sizeof(canfd_frame) + 8] = {};
  canfd_frame ok{};
  ok.can_id = 0x201;
  ok.len = 8;
  std::memcpy(big, &ok, sizeof ok);  // a valid frame at the front, 8 bytes of trailer
  ASSERT_EQ(::send(a, big, sizeof big, 0), static_cast<ssize_t>(sizeof big));
  EXPECT_FALSE(port.wait_for(0, 200, [](const Frame &) { return true; }));
  EXPECT_EQ(port.rejected_frames(), 1u);
  ::close(a);
}

TEST(SocketPort, OnlyTheFirstSenderPutsFramesOnTheBus) {
  const std::string path = "/tmp/sf_test_bus_one_" + std::to_string(::getpid()) + ".sock";
  SimBus bus("robot", BitRates{}, 1);
  const int bench = bus.attach("bench");
  SocketPort port(bus, path);
  port.accept_one_sender();
  const int listener = connect_to(path), host = connect_to(path), other = connect_to(path);
  ASSERT_TRUE(port.wait_for_client(1000));
  canfd_frame done{};
  done.can_id = 0x201;
  done.len = 8;
  ASSERT_EQ(::send(host, &done, sizeof done, 0), static_cast<ssize_t>(sizeof done));
  ASSERT_TRUE(port.wait_for(0, 1000, [](const Frame &f) { return f.id == 0x201; }));
  ASSERT_EQ(::send(other, &done, sizeof done, 0), static_cast<ssize_t>(sizeof done));
  EXPECT_FALSE(port.wait_for(0, 200, [](const Frame &f) { return f.id == 0x201; }));
  EXPECT_EQ(port.foreign_frames(), 1u);
  bus.advance_to(10'000'000);
  Frame f;
  ASSERT_TRUE(bus.receive(bench, f));
  EXPECT_FALSE(bus.receive(bench, f));  // the second client's frame never reached the bus
  ::close(listener);
  ::close(host);
  ::close(other);
}

TEST(SocketPort, WaitTimesOutWithoutPeers) {
  const std::string path = "/tmp/sf_test_bus_to_" + std::to_string(::getpid()) + ".sock";
  SimBus bus("robot", BitRates{}, 1);
  SocketPort port(bus, path);
  EXPECT_FALSE(port.wait_for_client(50));
}

}  // namespace
}  // namespace sf::bus
