// Cycle model of Thumb-2 instructions (encodings from arm-none-eabi-as for cortex-m4).
#include <gtest/gtest.h>

#include "cycle_model.hpp"
#include "flash_timing.hpp"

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
  EXPECT_EQ(cycles(0xE8D0, 0xF001, 2), 4u);  // tbb [r0, r1]: 2 + P (TRM table 3-1), P = 2
  EXPECT_EQ(cycles(0xE8D0, 0xF011, 2), 4u);  // tbh [r0, r1, lsl #1]
  EXPECT_EQ(cycles(0xE9D2, 0x0100, 2), 3u);  // ldrd r0, r1, [r2]: 1 + N
}

TEST(CycleModel, ConditionalBranchesAndLiteralLoads) {
  using sf::emu::thumb_conditional_branch;
  using sf::emu::thumb_literal_load;
  EXPECT_TRUE(thumb_conditional_branch(0xD0FE, 0));        // beq
  EXPECT_TRUE(thumb_conditional_branch(0xB108, 0));        // cbz r0
  EXPECT_TRUE(thumb_conditional_branch(0xF000, 0x8000));   // beq.w
  EXPECT_FALSE(thumb_conditional_branch(0xE7FE, 0));       // b
  EXPECT_FALSE(thumb_conditional_branch(0xF000, 0xB800));  // b.w
  EXPECT_FALSE(thumb_conditional_branch(0xDF00, 0));       // svc
  uint32_t address = 0;
  ASSERT_TRUE(thumb_literal_load(0x4802, 0, 0x1C, address));  // ldr r0, [pc, #8]
  EXPECT_EQ(address, 0x28u);
  ASSERT_TRUE(thumb_literal_load(0xF85F, 0x0008, 0x1E, address));  // ldr.w r0, [pc, #-8]
  EXPECT_EQ(address, 0x18u);
  ASSERT_TRUE(thumb_literal_load(0xED9F, 0x0A04, 0x22, address));  // vldr s0, [pc, #16]
  EXPECT_EQ(address, 0x34u);
  EXPECT_FALSE(thumb_literal_load(0x6808, 0, 0, address));       // ldr r0, [r1]
  EXPECT_FALSE(thumb_literal_load(0xF8D1, 0x0004, 0, address));  // ldr.w r0, [r1, #4]
}

TEST(CycleModel, FloatingPointInstructions) {
  EXPECT_EQ(cycles(0xEE80, 0x0A20, 2), 14u);  // vdiv.f32
  EXPECT_EQ(cycles(0xEEB1, 0x0AE0, 2), 14u);  // vsqrt.f32
  EXPECT_EQ(cycles(0xEE20, 0x0A20, 2), 1u);   // vmul.f32
  EXPECT_EQ(cycles(0xEEA0, 0x0A81, 2), 3u);   // vfma.f32
  EXPECT_EQ(cycles(0xEE10, 0x0AC1, 2), 3u);   // vnmla.f32 (TRM table 7-1: 3)
  EXPECT_EQ(cycles(0xEE10, 0x0A81, 2), 3u);   // vnmls.f32
  EXPECT_EQ(cycles(0xEE90, 0x0AC1, 2), 3u);   // vfnma.f32
  EXPECT_EQ(cycles(0xEE20, 0x0AC1, 2), 1u);   // vnmul.f32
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

// The ART accelerator model (flash_timing.hpp) on its own: LATENCY 4, prefetch and caches on
// as the firmware sets them (FLASH_ACR = 0x704).
TEST(FlashTiming, WaitStatesPrefetchAndCaches) {
  sf::emu::FlashTiming art;
  art.configure(0x704);
  const uint8_t four[8] = {4, 4, 4, 4, 4, 4, 4, 4};
  const uint8_t six[8] = {6, 6, 6, 6, 6, 6, 6, 6};
  // A branch to 8 words of 4-cycle code, cold: the first word waits LATENCY; each next one
  // the 5-cycle flash read less the 4 cycles spent on the word before (the prefetch).
  EXPECT_EQ(art.fetch(0, 8, four, false), 4u + 7u);
  EXPECT_EQ(art.fetch(0, 8, four, false), 0u);  // the same two lines again: hits
  // Code slower than the flash (6 cycles per word): the prefetch hides every sequential read.
  EXPECT_EQ(art.fetch(100, 8, six, false), 4u);
  // Falling through to the next word: prefetched while the core spent 6 cycles on word 107.
  EXPECT_EQ(art.fetch(108, 1, four, true), 0u);
  // Falling through within the word the previous block ended in: nothing to fetch.
  EXPECT_EQ(art.fetch(108, 1, four, true), 0u);
  // Prefetch off: every missed word waits LATENCY.
  art.configure(0x604 | (1u << 11) | (1u << 12));  // caches on, emptied; no prefetch
  EXPECT_EQ(art.fetch(200, 4, four, false), 16u);
  // 33 distinct lines through a 32-line cache: the first is evicted (least recently used).
  art.configure(0x704 | (1u << 11));
  for (uint32_t line = 0; line < 33; ++line) art.fetch(line * 4, 1, four, false);
  EXPECT_EQ(art.fetch(0, 1, four, false), 4u);
  EXPECT_EQ(art.fetch(32 * 4, 1, four, false), 0u);
  // Data cache: 8 lines of 32 bytes.
  EXPECT_EQ(art.data_read(0x1000), 4u);
  EXPECT_EQ(art.data_read(0x101C), 0u);
  EXPECT_EQ(art.data_read(0x1020), 4u);
  art.configure(0x000);  // zero wait states: nothing to wait for
  EXPECT_EQ(art.fetch(5000, 8, four, false), 0u);
  EXPECT_EQ(art.data_read(0x9000), 0u);
}
