// Cycle cost of Thumb-2 instructions on the Cortex-M4 (ARM Cortex-M4 TRM r0p1, table 3-1,
// and the FPv4-SP instruction timings), with fixed assumptions where the real count depends
// on run-time state: zero flash wait states (the ART accelerator hits), a taken
// unconditional branch 3 cycles (pipeline refill), a conditional branch 2 (the mean of 1
// not taken and 3 taken), loads 2, load/store multiple 1 + N, SDIV/UDIV 7 (mid of 2..12),
// VDIV/VSQRT 14, other VFP data processing 1 (multiply-accumulate 3). Decoded once per
// translated block, so the model costs nothing at run time.
#pragma once

#include <cstdint>

namespace sf::emu {

// Cycles of the instruction starting with halfword hw1 (hw2: the next halfword, used for
// 32-bit encodings). Sets `halfwords` to 1 or 2.
unsigned thumb_cycles(uint16_t hw1, uint16_t hw2, unsigned& halfwords);

}  // namespace sf::emu

namespace sf::emu {
// Memory words (or narrower units) the instruction stores: 0 for anything that does not
// write memory; PUSH/STM/VSTM/VPUSH count their registers (for the profiler).
unsigned thumb_stores(uint16_t hw1, uint16_t hw2);
}  // namespace sf::emu
