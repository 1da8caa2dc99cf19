#include <gtest/gtest.h>

#include "sf/bus/bit_timing.hpp"

namespace sf::bus {
namespace {

Frame make(uint32_t id, uint8_t len, uint8_t fill, uint8_t flags = kFlagBrs) {
  Frame f;
  f.id = id;
  f.len = len;
  f.flags = flags;
  f.data.fill(fill);
  return f;
}

TEST(BitTiming, FortyEightBytesOfAlternatingBitsAtOneAndFiveMbit) {
  // ID 0x021: one dynamic stuff bit (SOF + four zero ID bits); 0xAA data needs none.
  // Nominal: 17 arbitration (SOF..BRS) + 1 stuff + 13 tail = 31 bits = 31 us.
  // Data: ESI + DLC(4) + 384 + stuff count(4) + CRC-21 + 7 fixed stuff = 421 bits = 84.2 us.
  const FrameTiming t = frame_timing(make(0x021, 48, 0xAA), BitRates{});
  EXPECT_EQ(t.nominal_bits, 31u);
  EXPECT_EQ(t.data_bits, 421u);
  EXPECT_EQ(t.stuff_bits, 8u);
  EXPECT_EQ(t.duration_ns, 115'200u);
}

TEST(BitTiming, StaysWithinTheReadmeWorstCaseForFootState) {
  // protocol/README.md budgets 137.4 us for a 48-byte frame with worst-case stuffing.
  for (uint8_t fill : {0x00, 0xFF, 0x0F, 0x3C, 0xAA}) {
    const FrameTiming t = frame_timing(make(0x024, 48, fill), BitRates{});
    EXPECT_LE(t.duration_ns, 137'400u) << int(fill);
    EXPECT_GE(t.duration_ns, 115'000u) << int(fill);
  }
}

TEST(BitTiming, UniformBytesNeedMoreStuffBitsThanAlternatingOnes) {
  EXPECT_GT(frame_timing(make(0x021, 64, 0x00), BitRates{}).stuff_bits,
            frame_timing(make(0x021, 64, 0xAA), BitRates{}).stuff_bits + 90);
}

TEST(BitTiming, BitRateSwitchShortensTheDataPhase) {
  const Frame brs = make(0x200, 16, 0x11, kFlagBrs);
  const Frame slow = make(0x200, 16, 0x11, 0);
  const FrameTiming a = frame_timing(brs, BitRates{}), b = frame_timing(slow, BitRates{});
  EXPECT_EQ(a.data_bits, b.data_bits);
  EXPECT_EQ(b.duration_ns, uint64_t{b.nominal_bits + b.data_bits} * 1000u);
  EXPECT_EQ(a.duration_ns, uint64_t{a.nominal_bits} * 1000u + uint64_t{a.data_bits} * 200u);
}

TEST(BitTiming, FdLengths) {
  for (unsigned len : {0u, 8u, 12u, 16u, 20u, 24u, 32u, 48u, 64u}) EXPECT_TRUE(valid_fd_length(len));
  for (unsigned len : {9u, 13u, 33u, 65u}) EXPECT_FALSE(valid_fd_length(len));
  EXPECT_EQ(fd_dlc(48), 14u);
  EXPECT_EQ(fd_dlc(64), 15u);
}

}  // namespace
}  // namespace sf::bus
