#include <gtest/gtest.h>

#include "codec.hpp"

namespace sf::bench {
namespace {

TEST(Codec, JointStateRoundTripsWithE2eProtection) {
  Codec tx, rx;
  const sf::bus::Frame f = tx.encode(0x221, {{"Tick", 7}, {"Position_HFE", 0.6}, {"Torque_KFE", -12.5}}, 0);
  EXPECT_EQ(f.len, 32);
  std::map<std::string, double> v;
  std::string status;
  ASSERT_TRUE(rx.decode(f, v, status)) << status;
  EXPECT_EQ(v["Tick"], 7);
  EXPECT_NEAR(v["Position_HFE"], 0.6, 1e-6);
  EXPECT_NEAR(v["Torque_KFE"], -12.5, 0.01);
  sf::bus::Frame bad = tx.encode(0x221, {{"Tick", 8}}, 0);
  bad.data[10] ^= 0x04;
  EXPECT_FALSE(rx.decode(bad, v, status));
  EXPECT_EQ(status, "crc");
  EXPECT_FALSE(rx.decode(f, v, status));  // the same frame again
  EXPECT_EQ(status, "repeated");
}

TEST(Codec, UnknownSignalNameIsAnError) {
  Codec c;
  EXPECT_THROW(c.encode(0x221, {{"Nope", 1}}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace sf::bench
