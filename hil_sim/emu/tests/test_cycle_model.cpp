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

TEST(CycleModel, StoresCountedForTheProfiler) {
  using sf::emu::thumb_stores;
  EXPECT_EQ(thumb_stores(0xB5F0, 0), 5u);       // push {r4-r7, lr}
  EXPECT_EQ(thumb_stores(0x6008, 0), 1u);       // str r0, [r1]
  EXPECT_EQ(thumb_stores(0x6808, 0), 0u);       // ldr r0, [r1]
  EXPECT_EQ(thumb_stores(0x7008, 0), 1u);       // strb r0, [r1]
  EXPECT_EQ(thumb_stores(0x8008, 0), 1u);       // strh r0, [r1]
  EXPECT_EQ(thumb_stores(0x9000, 0), 1u);       // str r0, [sp]
  EXPECT_EQ(thumb_stores(0x5048, 0), 1u);       // str r0, [r1, r1]
  EXPECT_EQ(thumb_stores(0x5848, 0), 0u);       // ldr r0, [r1, r1]
  EXPECT_EQ(thumb_stores(0xC00E, 0), 3u);       // stmia r0!, {r1-r3}
  EXPECT_EQ(thumb_stores(0xF8C1, 0x0004), 1u);  // str.w r0, [r1, #4]
  EXPECT_EQ(thumb_stores(0xF8D1, 0x0004), 0u);  // ldr.w r0, [r1, #4]
  EXPECT_EQ(thumb_stores(0xE9CD, 0x0100), 2u);  // strd r0, r1, [sp]
  EXPECT_EQ(thumb_stores(0xE92D, 0x41F0), 6u);  // push.w {r4-r8, lr}
  EXPECT_EQ(thumb_stores(0xE8BD, 0x81F0), 0u);  // pop.w {r4-r8, pc}
  EXPECT_EQ(thumb_stores(0xED2D, 0x8A02), 2u);  // vpush {s16-s17}
  EXPECT_EQ(thumb_stores(0xED8D, 0x0A00), 1u);  // vstr s0, [sp]
  EXPECT_EQ(thumb_stores(0xED9D, 0x0A00), 0u);  // vldr s0, [sp]
  EXPECT_EQ(thumb_stores(0xEE20, 0x0A20), 0u);  // vmul.f32
}
