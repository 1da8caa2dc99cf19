#include "cycle_model.hpp"

namespace sf::emu {

namespace {
unsigned popcount16(unsigned v) { return static_cast<unsigned>(__builtin_popcount(v & 0xFFFFu)); }

unsigned cycles16(uint16_t hw) {
  if ((hw & 0xF800) == 0x4800) return 2;  // LDR literal
  if ((hw & 0xF000) == 0x5000) return 2;  // LDR/STR register offset
  if ((hw & 0xE000) == 0x6000 || (hw & 0xF000) == 0x8000 || (hw & 0xF000) == 0x9000) return 2;  // imm, SP
  if ((hw & 0xF600) == 0xB400) {                                                                // PUSH / POP
    const unsigned n = popcount16(hw & 0xFFu) + ((hw >> 8) & 1u);
    return 1 + n + (((hw & 0x0800) && (hw & 0x0100)) ? 3 : 0);  // POP {.., pc} also branches
  }
  if ((hw & 0xF000) == 0xC000) return 1 + popcount16(hw & 0xFFu);    // LDM / STM
  if ((hw & 0xF000) == 0xD000 && (hw & 0x0E00) != 0x0E00) return 2;  // B<cond>
  if ((hw & 0xF800) == 0xE000) return 3;                             // B
  if ((hw & 0xFF00) == 0x4700) return 3;                             // BX / BLX
  if ((hw & 0xF500) == 0xB100) return 2;                             // CBZ / CBNZ
  if ((hw & 0xFF87) == 0x4687) return 3;                             // MOV pc, Rm
  return 1;
}

unsigned cycles32(uint16_t hw1, uint16_t hw2) {
  if ((hw1 & 0xF800) == 0xF000 && (hw2 & 0x8000)) {                      // branches and misc control
    if ((hw2 & 0x5000) == 0x5000) return 4;                              // BL
    if ((hw2 & 0x5000) == 0x1000) return 3;                              // B.W
    if ((hw2 & 0x5000) == 0x0000 && (hw1 & 0x0380) != 0x0380) return 2;  // B<cond>.W
    return 1;                                                            // MSR/MRS/barriers/hints
  }
  if ((hw1 & 0xFE00) == 0xF800) return 2;                              // LDR/STR (all widths)
  if ((hw1 & 0xFFF0) == 0xE8D0 && (hw2 & 0xFFE0) == 0xF000) return 4;  // TBB/TBH: 2 + P (P = 2)
  if ((hw1 & 0xFE40) == 0xE840) return 3;                              // LDRD/STRD, LDREX/STREX
  if ((hw1 & 0xFE40) == 0xE800) {  // LDM/STM, IA and DB (bit 8, P, is outside the mask), PUSH.W/POP.W
    return 1 + popcount16(hw2) + ((hw1 & 0x0010) && (hw2 & 0x8000) ? 3 : 0);
  }
  if ((hw1 & 0xFFD0) == 0xFB90) return 7;                                 // SDIV / UDIV
  if ((hw1 & 0xFF80) == 0xFB80) return 1;                                 // long multiplies (1, MLAL 2..)
  if ((hw1 & 0xFF80) == 0xFB00) return (hw2 & 0xF000) == 0xF000 ? 1 : 2;  // MUL / MLA, MLS
  if ((hw1 & 0xEC00) == 0xEC00 && (hw2 & 0x0E00) == 0x0A00) {             // FPv4-SP (coprocessor 10/11)
    if ((hw1 & 0xFF00) == 0xEC00) {                                       // VLDMIA/VSTMIA/VPOP, VMOV x2
      return (hw1 & 0x0080) ? 1 + (hw2 & 0xFFu) : 2;                      // 1 + N words
    }
    if ((hw1 & 0xFF00) == 0xED00) {  // VLDR/VSTR, or VSTMDB/VPUSH (W)
      return (hw1 & 0x0020) ? 1 + (hw2 & 0xFFu) : 2;
    }
    if ((hw1 & 0xFFB0) == 0xEE80 && (hw2 & 0x0050) == 0x0000) return 14;  // VDIV
    if ((hw1 & 0xFFBF) == 0xEEB1 && (hw2 & 0x00D0) == 0x00C0) return 14;  // VSQRT
    // VMLA/VMLS (EE00), VNMLA/VNMLS (EE10), VFMA/VFMS (EEA0), VFNMA/VFNMS (EE90): 3 each.
    if ((hw1 & 0xFFB0) == 0xEE00 || (hw1 & 0xFFB0) == 0xEE10 || (hw1 & 0xFFB0) == 0xEEA0 || (hw1 & 0xFFB0) == 0xEE90) {
      return 3;
    }
    if (hw1 == 0xEEF1 && (hw2 & 0x0F10) == 0x0A10) return 2;  // VMRS (FPSCR to APSR)
    return 1;
  }
  return 1;
}
}  // namespace

unsigned thumb_cycles(uint16_t hw1, uint16_t hw2, unsigned &halfwords) {
  // Thumb-2: a first halfword whose top five bits are 0b11101, 0b11110 or 0b11111 starts a
  // 32-bit instruction.
  if ((hw1 >> 11) >= 0x1D) {
    halfwords = 2;
    return cycles32(hw1, hw2);
  }
  halfwords = 1;
  return cycles16(hw1);
}

}  // namespace sf::emu

namespace sf::emu {

unsigned thumb_stores(uint16_t hw1, uint16_t hw2) {
  if ((hw1 >> 11) >= 0x1D) {  // 32-bit encodings; bit 4 of hw1 is L (load) in all of these
    if (hw1 & 0x0010) return 0;
    if ((hw1 & 0xFF00) == 0xF800) return (hw1 & 0x0060) != 0x0060 ? 1 : 0;      // STRB/STRH/STR
    if ((hw1 & 0xFE40) == 0xE840) return (hw1 & 0x0120) ? 2 : 1;                // STRD (P or W) / STREX
    if ((hw1 & 0xFE40) == 0xE800) return popcount16(hw2);                       // STM / PUSH.W
    if ((hw2 & 0x0E00) == 0x0A00) {                                             // FPv4-SP
      if ((hw1 & 0xFF30) == 0xED00) return (hw2 & 0x0100) ? 2 : 1;              // VSTR S / D
      if ((hw1 & 0xFE00) == 0xEC00 && (hw1 & 0x01A0) != 0) return hw2 & 0xFFu;  // VSTM / VPUSH (words)
    }
    return 0;
  }
  if ((hw1 & 0xF000) == 0x5000) return (hw1 & 0x0E00) <= 0x0400 ? 1 : 0;  // STR/STRH/STRB reg
  if ((hw1 & 0xE800) == 0x6000 || (hw1 & 0xF800) == 0x8000 || (hw1 & 0xF800) == 0x9000) {
    return 1;  // STR/STRB/STRH immediate, STR SP-relative
  }
  if ((hw1 & 0xFE00) == 0xB400) return popcount16(hw1 & 0xFFu) + ((hw1 >> 8) & 1u);  // PUSH
  if ((hw1 & 0xF800) == 0xC000) return popcount16(hw1 & 0xFFu);                      // STMIA
  return 0;
}

}  // namespace sf::emu

namespace sf::emu {

bool thumb_conditional_branch(uint16_t hw1, uint16_t hw2) {
  if ((hw1 >> 11) >= 0x1D) {  // B<cond>.W: 11110 S cond(not 111x) imm6 | 10 J1 0 J2 imm11
    return (hw1 & 0xF800) == 0xF000 && (hw2 & 0xD000) == 0x8000 && (hw1 & 0x0380) != 0x0380;
  }
  return ((hw1 & 0xF000) == 0xD000 && (hw1 & 0x0E00) != 0x0E00) || (hw1 & 0xF500) == 0xB100;
}

bool thumb_literal_load(uint16_t hw1, uint16_t hw2, uint32_t pc, uint32_t &address) {
  const uint32_t base = (pc + 4) & ~3u;  // Align(PC, 4), PC reading as the instruction + 4
  if ((hw1 >> 11) < 0x1D) {
    if ((hw1 & 0xF800) != 0x4800) return false;  // LDR Rt, [PC, #imm8 * 4]
    address = base + (hw1 & 0xFFu) * 4;
    return true;
  }
  const bool up = hw1 & 0x0080;
  if ((hw1 & 0xFE1F) == 0xF81F) {  // LDR/LDRB/LDRH/LDRSB/LDRSH (literal), imm12
    address = up ? base + (hw2 & 0xFFFu) : base - (hw2 & 0xFFFu);
    return true;
  }
  if ((hw1 & 0xFF3F) == 0xED1F && (hw2 & 0x0E00) == 0x0A00) {  // VLDR (literal), imm8 * 4
    address = up ? base + (hw2 & 0xFFu) * 4 : base - (hw2 & 0xFFu) * 4;
    return true;
  }
  return false;
}

}  // namespace sf::emu
