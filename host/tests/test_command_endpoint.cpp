// The live command endpoint: message parsing (every malformed form refused with a reason),
// the watchdog, and a real UDP round trip on 127.0.0.1.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "sf/host/command_endpoint.h"

namespace sf::host {
namespace {

bool parse(const std::string &s, CommandMessage &m, std::string &why) {
  const char *w = "";
  const bool ok = parse_command_message(s.data(), s.size(), m, &w);
  why = w;
  return ok;
}

TEST(CommandMessage, ParsesEveryVerb) {
  CommandMessage m;
  std::string why;
  ASSERT_TRUE(parse("vel 0.3 -0.1 0.25\n", m, why)) << why;
  EXPECT_EQ(m.verb, CommandVerb::kVelocity);
  EXPECT_DOUBLE_EQ(m.vx_mps, 0.3);
  EXPECT_DOUBLE_EQ(m.vy_mps, -0.1);
  EXPECT_DOUBLE_EQ(m.wz_radps, 0.25);
  ASSERT_TRUE(parse("walk", m, why));
  EXPECT_EQ(m.verb, CommandVerb::kWalk);
  ASSERT_TRUE(parse("  stand ", m, why));
  EXPECT_EQ(m.verb, CommandVerb::kStand);
  ASSERT_TRUE(parse("mode standard", m, why));
  EXPECT_EQ(m.verb, CommandVerb::kModeStandard);
  ASSERT_TRUE(parse("mode terrain_aware", m, why));
  EXPECT_EQ(m.verb, CommandVerb::kModeTerrainAware);
  ASSERT_TRUE(parse("status", m, why));
  EXPECT_EQ(m.verb, CommandVerb::kStatus);
}

TEST(CommandMessage, RefusesMalformedMessagesWithAReason) {
  CommandMessage m;
  m.verb = CommandVerb::kWalk;
  std::string why;
  const struct {
    std::string text, reason;
  } bad[] = {
      {"", "empty message"},
      {"   ", "empty message"},
      {"run", "unknown verb"},
      {"vel 0.3 0.0", "'vel' needs three numbers"},
      {"vel 0.3 0.0 0.1 9", "too many fields"},
      {"vel 0.3 x 0.1", "not a finite number"},
      {"vel nan 0 0", "not a finite number"},
      {"vel 1e999 0 0", "not a finite number"},
      {"vel 0.3abc 0 0", "not a finite number"},
      {"walk now", "take no fields"},
      {"mode fast", "must be standard or terrain_aware"},
      {"mode", "needs one of"},
      {std::string("vel\0 1 2 3", 10), "not printable ASCII"},
      {std::string(200, 'a'), "longer than 128 bytes"},
  };
  for (const auto &b : bad) {
    EXPECT_FALSE(parse(b.text, m, why)) << b.text;
    EXPECT_NE(why.find(b.reason), std::string::npos) << b.text << " -> " << why;
    EXPECT_EQ(m.verb, CommandVerb::kWalk) << "a refused message changed the output";
  }
}

TEST(LiveCommand, WatchdogZeroesASilentSource) {
  LiveCommand live;
  EXPECT_FALSE(live.active());
  CommandMessage vel;
  vel.verb = CommandVerb::kVelocity;
  vel.vx_mps = 0.4;
  vel.wz_radps = -0.2;
  live.apply(vel, 10.0);
  CommandMessage walk;
  walk.verb = CommandVerb::kWalk;
  live.apply(walk, 10.0);
  EXPECT_TRUE(live.active());
  EXPECT_DOUBLE_EQ(live.at(10.4).vx_mps, 0.4);
  EXPECT_TRUE(live.at(10.4).walk);
  EXPECT_FALSE(live.expired(10.5));
  EXPECT_TRUE(live.expired(10.51));
  EXPECT_EQ(live.at(10.51).vx_mps, 0.0);
  EXPECT_EQ(live.at(10.51).wz_radps, 0.0);
  EXPECT_TRUE(live.at(10.51).walk);  // still trotting in place: the robot stops, not falls
  live.apply(vel, 11.0);
  EXPECT_DOUBLE_EQ(live.at(11.1).vx_mps, 0.4);
}

TEST(CommandEndpoint, UdpRoundTripOnLoopback) {
  // Find a free port: bind port 0 once, read it back, close, then open the endpoint there.
  int probe = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(probe, reinterpret_cast<sockaddr *>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ::getsockname(probe, reinterpret_cast<sockaddr *>(&a), &len);
  const int port = ntohs(a.sin_port);
  ::close(probe);
  CommandEndpoint ep(port);
  EXPECT_THROW(CommandEndpoint again(port), std::runtime_error);  // port in use, named

  int client = ::socket(AF_INET, SOCK_DGRAM, 0);
  const char msg[] = "vel 0.2 0 0";
  ASSERT_GT(::sendto(client, msg, sizeof msg - 1, 0, reinterpret_cast<sockaddr *>(&a), sizeof a), 0);
  CommandMessage m;
  const char *why = "";
  int r = 0;
  for (int k = 0; k < 1000 && r == 0; ++k) {
    r = ep.poll(m, &why);
    if (r == 0) ::usleep(1000);
  }
  ASSERT_EQ(r, 1) << why;
  EXPECT_DOUBLE_EQ(m.vx_mps, 0.2);
  ep.reply("status ok", 9);
  char buf[64] = {};
  timeval tv{2, 0};
  ::setsockopt(client, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  const ssize_t n = ::recv(client, buf, sizeof buf - 1, 0);
  ASSERT_EQ(n, 9);
  EXPECT_STREQ(buf, "status ok");
  const char junk[] = "jump";
  ::sendto(client, junk, sizeof junk - 1, 0, reinterpret_cast<sockaddr *>(&a), sizeof a);
  r = 0;
  for (int k = 0; k < 1000 && r == 0; ++k) {
    r = ep.poll(m, &why);
    if (r == 0) ::usleep(1000);
  }
  EXPECT_EQ(r, -1);
  EXPECT_NE(std::string(why).find("unknown verb"), std::string::npos);
  ::close(client);
}

}  // namespace
}  // namespace sf::host
