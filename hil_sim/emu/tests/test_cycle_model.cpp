// Cycle model of Thumb-2 instructions (encodings from arm-none-eabi-as for cortex-m4).
#include <gtest/gtest.h>

#include "cycle_model.hpp"

using sf::emu::thumb_cycles;

namespace {
unsigned cycles(uint16_t hw1, uint16_t hw2, unsigned expect_halfwords) {
  unsigned halfwords = 0;
  const unsigned c = thumb_cycles(hw1, hw2, halfwords);
  EXPECT_EQ(halfwords, expect_halfwords) << std::hex << hw1;
  return c;
}
}  // namespace

TEST(CycleModel, IntegerInstructions) {
  EXPECT_EQ(cycles(0x3001, 0, 1), 1u);       // adds r0, #1
  EXPECT_EQ(cycles(0x6808, 0, 1), 2u);       // ldr r0, [r1]
  EXPECT_EQ(cycles(0xB5F0, 0, 1), 6u);       // push {r4-r7, lr}
  EXPECT_EQ(cycles(0xBD10, 0, 1), 6u);       // pop {r4, pc}: 1 + 2 + branch
  EXPECT_EQ(cycles(0xE7FE, 0, 1), 3u);       // b
  EXPECT_EQ(cycles(0xD0FE, 0, 1), 2u);       // beq (mean of taken / not taken)
  EXPECT_EQ(cycles(0xF7FF, 0xFFFE, 2), 4u);  // bl
  EXPECT_EQ(cycles(0xFB90, 0xF0F1, 2), 7u);  // sdiv
  EXPECT_EQ(cycles(0xF8D1, 0x0004, 2), 2u);  // ldr.w r0, [r1, #4]
  EXPECT_EQ(cycles(0xE8B0, 0x001E, 2), 5u);  // ldmia.w r0!, {r1-r4}
}

TEST(CycleModel, FloatingPointInstructions) {
  EXPECT_EQ(cycles(0xEE80, 0x0A20, 2), 14u);  // vdiv.f32
  EXPECT_EQ(cycles(0xEEB1, 0x0AE0, 2), 14u);  // vsqrt.f32
  EXPECT_EQ(cycles(0xEE20, 0x0A20, 2), 1u);   // vmul.f32
  EXPECT_EQ(cycles(0xEEA0, 0x0A81, 2), 3u);   // vfma.f32
  EXPECT_EQ(cycles(0xED90, 0x0A00, 2), 2u);   // vldr
  EXPECT_EQ(cycles(0xED2D, 0x8A02, 2), 3u);   // vpush {s16-s17}
}
