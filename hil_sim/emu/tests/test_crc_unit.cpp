// The CRC calculation unit against the catalogued check values of "123456789".
#include <gtest/gtest.h>

#include <cstring>

#include "crc_unit.hpp"
#include "register_access.hpp"

using namespace sf::emu;
using sf::emu::test::rd;
using sf::emu::test::wr;

namespace {
const uint8_t kCheck[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};

void start(CrcUnit &crc, uint32_t cr, uint32_t pol, uint32_t init) {
  wr(crc, 0x14, pol);
  wr(crc, 0x10, init);
  wr(crc, 0x08, cr | 1u);  // RESET loads INIT
}
}  // namespace

TEST(CrcUnit, Crc16CcittFalseByteWrites) {
  VirtualClock clock;
  CrcUnit crc(clock);
  start(crc, 1u << 3, 0x1021, 0xFFFF);  // POLYSIZE = 16
  for (uint8_t b : kCheck) ASSERT_TRUE(crc.write(0x00, 1, b));
  EXPECT_EQ(rd(crc, 0x00), 0x29B1u);
  EXPECT_EQ(rd(crc, 0x08) & 1u, 0u);  // RESET reads back 0
}

TEST(CrcUnit, Crc16WordWritesShiftTheMostSignificantByteFirst) {
  VirtualClock clock;
  CrcUnit crc(clock);
  start(crc, 1u << 3, 0x1021, 0xFFFF);
  // "1234" as one big-endian word, "5678" as two half-words, "9" as a byte.
  ASSERT_TRUE(crc.write(0x00, 4, 0x31323334u));
  ASSERT_TRUE(crc.write(0x00, 2, 0x3536u));
  ASSERT_TRUE(crc.write(0x00, 2, 0x3738u));
  ASSERT_TRUE(crc.write(0x00, 1, 0x39u));
  EXPECT_EQ(rd(crc, 0x00), 0x29B1u);
}

TEST(CrcUnit, Crc32WithInputAndOutputReversalAfterReset) {
  VirtualClock clock;
  CrcUnit crc(clock);
  crc.reset();                                // POLYSIZE 32, POL 0x04C11DB7, INIT 0xFFFFFFFF
  wr(crc, 0x08, (1u << 5) | (1u << 7) | 1u);  // REV_IN by byte, REV_OUT, RESET
  for (uint8_t b : kCheck) ASSERT_TRUE(crc.write(0x00, 1, b));
  EXPECT_EQ(rd(crc, 0x00) ^ 0xFFFFFFFFu, 0xCBF43926u);  // CRC-32 (ISO-HDLC)
}

TEST(CrcUnit, Crc8AndSeededContinuation) {
  VirtualClock clock;
  CrcUnit crc(clock);
  start(crc, 2u << 3, 0x07, 0x00);  // CRC-8 (SMBus): poly 0x07, init 0
  for (uint8_t b : kCheck) ASSERT_TRUE(crc.write(0x00, 1, b));
  EXPECT_EQ(rd(crc, 0x00), 0xF4u);
  // A CRC-16 over two pieces: the first's result is the second's INIT.
  start(crc, 1u << 3, 0x1021, 0xFFFF);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(crc.write(0x00, 1, kCheck[i]));
  const uint32_t mid = rd(crc, 0x00);
  start(crc, 1u << 3, 0x1021, mid);
  for (int i = 4; i < 9; ++i) ASSERT_TRUE(crc.write(0x00, 1, kCheck[i]));
  EXPECT_EQ(rd(crc, 0x00), 0x29B1u);
}

TEST(CrcUnit, Crc7IsShiftedInBitByBit) {
  VirtualClock clock;
  CrcUnit crc(clock);
  start(crc, 3u << 3, 0x09, 0x00);  // POLYSIZE = 7: CRC-7/MMC
  for (uint8_t b : kCheck) ASSERT_TRUE(crc.write(0x00, 1, b));
  EXPECT_EQ(rd(crc, 0x00), 0x75u);
}

TEST(CrcUnit, BackToBackWritesStallTheCoreUntilTheComputationIsDone) {
  VirtualClock clock;
  CrcUnit crc(clock);
  start(crc, 1u << 3, 0x1021, 0xFFFF);
  clock.cycles = 100;
  ASSERT_TRUE(crc.write(0x00, 4, 0x31323334u));  // busy for 4 cycles
  ASSERT_TRUE(crc.write(0x00, 4, 0x35363738u));  // issued in the same block: waits
  EXPECT_EQ(clock.cycles, 104u);
  rd(crc, 0x00);
  EXPECT_EQ(clock.cycles, 108u);
  uint32_t v = 0;
  EXPECT_FALSE(crc.read(0x0C, 4, v));   // reserved: reported by the bus
  EXPECT_FALSE(crc.write(0x08, 1, 1));  // control registers are 32-bit only
}
