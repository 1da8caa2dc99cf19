// CanLink implementations: the bench transport against a real SOCK_SEQPACKET listener, and
// SocketCAN's open path (this kernel may lack AF_CAN; then the error must say EAFNOSUPPORT).
#include <gtest/gtest.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_server.h"
#include "sf/host/can_link.h"

namespace sf::host {
namespace {

using test::BenchServer;

TEST(BenchLink, FramesCrossBothWays) {
  BenchServer server;
  auto link = open_bench(server.path());
  server.accept_client();
  ASSERT_GE(server.conn(), 0);

  CanFrame out;
  out.id = 0x211;
  out.len = 16;
  out.flags = kCanFdFlagBrs;
  for (int i = 0; i < 16; ++i) out.data[i] = static_cast<uint8_t>(i * 7);
  ASSERT_TRUE(link->send(out));
  canfd_frame k{};
  ASSERT_EQ(::recv(server.conn(), &k, sizeof k, 0), static_cast<ssize_t>(sizeof k));
  EXPECT_EQ(k.can_id, 0x211u);
  EXPECT_EQ(k.len, 16);
  EXPECT_EQ(k.flags, kCanFdFlagBrs);
  EXPECT_EQ(std::memcmp(k.data, out.data.data(), 16), 0);

  canfd_frame from_bench{};
  from_bench.can_id = 0x021;
  from_bench.len = 48;
  from_bench.data[47] = 0xAB;
  ASSERT_EQ(::send(server.conn(), &from_bench, sizeof from_bench, 0), static_cast<ssize_t>(sizeof from_bench));
  CanFrame in;
  ASSERT_EQ(link->receive(in, 1000), RecvStatus::kFrame);
  EXPECT_EQ(in.id, 0x021u);
  EXPECT_EQ(in.len, 48);
  EXPECT_EQ(in.data[47], 0xAB);
  EXPECT_EQ(link->stats().rx_frames, 1u);
  EXPECT_EQ(link->stats().tx_frames, 1u);
  EXPECT_EQ(link->receive(in, 0), RecvStatus::kTimeout);
}

TEST(BenchLink, MalformedPacketIsCountedAndDropped) {
  BenchServer server;
  auto link = open_bench(server.path());
  server.accept_client();
  const uint8_t short_packet[10] = {1, 2, 3};
  ASSERT_EQ(::send(server.conn(), short_packet, sizeof short_packet, 0), 10);
  CanFrame in;
  EXPECT_EQ(link->receive(in, 1000), RecvStatus::kTimeout);
  EXPECT_EQ(link->stats().rx_malformed, 1u);
  EXPECT_EQ(link->stats().rx_frames, 0u);
}

TEST(BenchLink, PeerCloseIsReported) {
  BenchServer server;
  auto link = open_bench(server.path());
  server.accept_client();
  server.close_client();
  CanFrame in;
  EXPECT_EQ(link->receive(in, 1000), RecvStatus::kClosed);
}

TEST(BenchLink, RejectsOversizedFrame) {
  BenchServer server;
  auto link = open_bench(server.path());
  CanFrame bad;
  bad.id = 0x800;  // not an 11-bit ID
  EXPECT_FALSE(link->send(bad));
  EXPECT_EQ(link->stats().tx_failures, 1u);
}

TEST(BenchLink, MissingSocketNamesThePathAndErrno) {
  try {
    open_bench("/tmp/sf_no_such_dir_for_test/foot_bus.sock");
    FAIL() << "expected LinkError";
  } catch (const LinkError &e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/tmp/sf_no_such_dir_for_test/foot_bus.sock"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ENOENT"), std::string::npos) << msg;
  }
}

TEST(SocketCanLink, OpenFailsWithAClearError) {
  // Without AF_CAN (this build machine) the error is EAFNOSUPPORT; with AF_CAN the interface
  // does not exist and the error is ENODEV. Either way: a LinkError naming the interface.
  try {
    open_socketcan("sfnone0");
    FAIL() << "expected LinkError";
  } catch (const LinkError &e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("socketcan:sfnone0"), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("EAFNOSUPPORT") != std::string::npos || msg.find("ENODEV") != std::string::npos) << msg;
  }
}

TEST(SocketCanLink, RejectsOverlongInterfaceName) {
  EXPECT_THROW(open_socketcan("an_interface_name_far_too_long"), LinkError);
}

}  // namespace
}  // namespace sf::host
