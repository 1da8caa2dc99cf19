// Cycle cost of Thumb-2 instructions on the Cortex-M4 (ARM Cortex-M4 TRM r0p1, DDI 0439,
// table 3-1, and the FPv4-SP instruction timings, table 7-1), with fixed assumptions where
// the real count depends on run-time state: zero flash wait states (the default "m4" model;
// the "silicon" model adds them: flash_timing.hpp), a pipeline refill P of 2 cycles (TRM: 1..3),
// so a taken unconditional branch 1 + P = 3 and TBB/TBH 2 + P = 4, a conditional branch 2
// (the mean of 1 not taken and 3 taken; the silicon model charges 1 or 3 by the direction
// taken), loads 2, load/store multiple 1 + N, SDIV/UDIV 7 (mid of 2..12), VDIV/VSQRT 14,
// other VFP data processing 1, multiply-accumulate (VMLA/VMLS, VNMLA/VNMLS, VFMA/VFMS,
// VFNMA/VFNMS) 3. Decoded once per translated block, so the model costs nothing at run time.
#pragma once

#include <cstdint>

namespace sf::emu {

// Cycles of the instruction starting with halfword hw1 (hw2: the next halfword, used for
// 32-bit encodings). Sets `halfwords` to 1 or 2.
unsigned thumb_cycles(uint16_t hw1, uint16_t hw2, unsigned &halfwords);

}  // namespace sf::emu

namespace sf::emu {
// Memory words (or narrower units) the instruction stores: 0 for anything that does not
// write memory; PUSH/STM/VSTM/VPUSH count their registers (for the profiler).
unsigned thumb_stores(uint16_t hw1, uint16_t hw2);
}  // namespace sf::emu

namespace sf::emu {
// B<cond>, B<cond>.W, CBZ/CBNZ: the instructions whose cost depends on the direction taken.
bool thumb_conditional_branch(uint16_t hw1, uint16_t hw2);
// A PC-relative load (LDR/LDRB/LDRH/LDRSB/LDRSH/VLDR literal) at `pc`: sets the address read.
bool thumb_literal_load(uint16_t hw1, uint16_t hw2, uint32_t pc, uint32_t &address);
}  // namespace sf::emu
