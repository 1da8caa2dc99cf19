#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "codec.hpp"

namespace sf::bench {
namespace {

namespace proto = sf::proto;

TEST(Codec, JointStateRoundTripsWithE2eProtection) {
  Codec tx, rx;
  proto::JointState js;
  js.tick = 7;
  js.position_hfe = 0.6;
  js.torque_kfe = -12.5;
  const sf::bus::Frame f = tx.encode(proto::JointState::id(proto::kNodeLf), js, 0);
  EXPECT_EQ(f.id, 0x221u);
  EXPECT_EQ(f.len, proto::JointState::kBytes);
  Codec::Values v{};
  const char *status = "";
  ASSERT_TRUE(rx.decode(f, v, status)) << status;
  const auto back = proto::JointState::from_values(v.data());
  EXPECT_EQ(back.tick, 7u);
  EXPECT_NEAR(back.position_hfe, 0.6, 1e-6);
  EXPECT_NEAR(back.torque_kfe, -12.5, 0.01);
  js.tick = 8;
  sf::bus::Frame bad = tx.encode(proto::JointState::id(proto::kNodeLf), js, 0);
  bad.data[10] ^= 0x04;
  EXPECT_FALSE(rx.decode(bad, v, status));
  EXPECT_EQ(std::string(status), "crc");
  EXPECT_FALSE(rx.decode(f, v, status));  // the same frame again
  EXPECT_EQ(std::string(status), "repeated");
}

TEST(Codec, AnIdOutsideTheProtocolIsAnError) {
  Codec c;
  EXPECT_THROW(c.encode(0x7FE, proto::LockstepDone{}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace sf::bench
