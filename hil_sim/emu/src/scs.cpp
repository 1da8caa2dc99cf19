#include "scs.hpp"

namespace sf::emu {

void Scs::reset() {
  systick_.reset();
  iser_.fill(0);
  ispr_.fill(0);
  ipr_.fill(0);
  shpr_.fill(0);
  vtor_ = scr_ = shcsr_ = cpacr_ = demcr_ = dhcsr_ = fpcar_ = fpdscr_ = aircr_prigroup_ = 0;
  ccr_ = 0x200;
  fpccr_ = 0xC0000000u;
}

uint32_t Scs::pending_word(unsigned word) {
  if (lines_) ispr_[word] |= lines_(word);
  return ispr_[word];
}

bool Scs::enabled_irq_pending() {
  for (unsigned w = 0; w < iser_.size(); ++w) {
    if (iser_[w] && (pending_word(w) & iser_[w])) return true;
  }
  return false;
}

bool Scs::enabled_irq_latched() const {
  for (unsigned w = 0; w < iser_.size(); ++w) {
    if (iser_[w] & ispr_[w]) return true;
  }
  return false;
}

bool Scs::read_word(uint32_t off, uint32_t &v) {
  if (off >= 0x100 && off < 0x140) {
    v = iser_[(off - 0x100) / 4];
    return true;
  }  // ISER
  if (off >= 0x180 && off < 0x1C0) {
    v = iser_[(off - 0x180) / 4];
    return true;
  }  // ICER
  if (off >= 0x200 && off < 0x240) {
    v = pending_word((off - 0x200) / 4);
    return true;
  }  // ISPR
  if (off >= 0x280 && off < 0x2C0) {
    v = pending_word((off - 0x280) / 4);
    return true;
  }  // ICPR
  if (off >= 0x300 && off < 0x340) {
    v = 0;
    return true;
  }  // IABR
  if (off >= 0x400 && off < 0x5F0) {
    const uint32_t i = off - 0x400;
    v = ipr_[i] | ipr_[i + 1] << 8 | ipr_[i + 2] << 16 | static_cast<uint32_t>(ipr_[i + 3]) << 24;
    return true;
  }
  switch (off) {
    case 0x004: v = 3; return true;  // ICTR: up to 128 interrupt lines (G474 has 102)
    case 0x008: v = 0; return true;  // ACTLR
    case 0x010: v = systick_.read_csr(); return true;
    case 0x014: v = systick_.rvr(); return true;
    case 0x018: v = systick_.read_cvr(); return true;
    case 0x01C: v = systick_.calib(); return true;
    case 0xD00: v = 0x410FC241u; return true;                         // CPUID: Cortex-M4 r0p1
    case 0xD04: v = systick_.pending() ? 1u << 26 : 0u; return true;  // ICSR.PENDSTSET
    case 0xD08: v = vtor_; return true;
    case 0xD0C: v = 0xFA050000u | (aircr_prigroup_ << 8); return true;
    case 0xD10: v = scr_; return true;
    case 0xD14: v = ccr_; return true;
    case 0xD18:
    case 0xD1C:
    case 0xD20: v = shpr_[(off - 0xD18) / 4]; return true;
    case 0xD24: v = shcsr_; return true;
    case 0xD28:
    case 0xD2C:
    case 0xD30:
    case 0xD34:
    case 0xD38:
    case 0xD3C: v = 0; return true;  // fault status/address: no fault is ever recorded (lockup instead)
    case 0xD88: v = cpacr_; return true;
    case 0xDF0: v = dhcsr_; return true;  // no debugger attached: C_DEBUGEN = 0
    case 0xDFC: v = demcr_; return true;
    case 0xF34: v = fpccr_; return true;
    case 0xF38: v = fpcar_; return true;
    case 0xF3C: v = fpdscr_; return true;
    default: return false;
  }
}

bool Scs::write_word(uint32_t off, uint32_t v) {
  if (off >= 0x100 && off < 0x140) {
    iser_[(off - 0x100) / 4] |= v;
    return true;
  }
  if (off >= 0x180 && off < 0x1C0) {
    iser_[(off - 0x180) / 4] &= ~v;
    return true;
  }
  if (off >= 0x200 && off < 0x240) {
    ispr_[(off - 0x200) / 4] |= v;
    return true;
  }
  if (off >= 0x280 && off < 0x2C0) {
    ispr_[(off - 0x280) / 4] &= ~v;
    pending_word((off - 0x280) / 4);  // a line still asserted pends again at once
    return true;
  }
  if (off >= 0x400 && off < 0x5F0) {
    const uint32_t i = off - 0x400;
    for (int b = 0; b < 4; ++b) ipr_[i + b] = static_cast<uint8_t>((v >> (8 * b)) & 0xF0u);
    return true;
  }
  switch (off) {
    case 0x010: systick_.write_csr(v); return true;
    case 0x014: systick_.write_rvr(v); return true;
    case 0x018: systick_.write_cvr(); return true;
    case 0xD04:
      if (v & (1u << 25)) systick_.clear_pending();  // PENDSTCLR
      return true;
    case 0xD08: vtor_ = v & 0xFFFFFF80u; return true;
    case 0xD0C:
      if ((v >> 16) != 0x05FA) return true;  // wrong VECTKEY: the write is ignored
      aircr_prigroup_ = (v >> 8) & 7u;
      if (v & (1u << 2)) reset_request_();  // SYSRESETREQ
      return true;
    case 0xD10: scr_ = v & 0x16u; return true;
    case 0xD14: ccr_ = (v & 0x31Bu) | 0x200u; return true;
    case 0xD18:
    case 0xD1C:
    case 0xD20: shpr_[(off - 0xD18) / 4] = v & 0xF0F0F0F0u; return true;
    case 0xD24: shcsr_ = v & 0x70000u; return true;
    case 0xD28:
    case 0xD2C: return true;                            // write-one-to-clear fault status: nothing set
    case 0xD88: cpacr_ = v & 0x00F00000u; return true;  // CP10/CP11 (Unicorn ignores it)
    case 0xDFC:
      if (((demcr_ ^ v) >> 24) & 1u && trace_change_) trace_change_();
      demcr_ = v & 0x010F07F1u;
      return true;
    case 0xF34: fpccr_ = v & 0xC00001FBu; return true;
    case 0xF38: fpcar_ = v & ~7u; return true;
    case 0xF3C: fpdscr_ = v & 0x07C00000u; return true;
    default: return false;
  }
}

void Dwt::reset() {
  ctrl_ = 0x40000000u;
  base_ = 0;
  anchor_ = clock_.cycles;
}

void Dwt::freeze_count() {
  base_ = cyccnt();
  anchor_ = clock_.cycles;
}

uint32_t Dwt::cyccnt() const {
  if (!counting()) return base_;
  return base_ + static_cast<uint32_t>(clock_.cycles - anchor_);
}

bool Dwt::read_word(uint32_t off, uint32_t &v) {
  switch (off) {
    case 0x000: v = ctrl_; return true;
    case 0x004: v = cyccnt(); return true;
    case 0xFB4: v = 0; return true;  // LSR: no lock on the DWT of the M4 as used here
    default: return false;
  }
}

bool Dwt::write_word(uint32_t off, uint32_t v) {
  switch (off) {
    case 0x000: {
      const uint32_t count = cyccnt();
      ctrl_ = (ctrl_ & 0xF0000000u) | (v & 0x0FFFFFFFu);
      base_ = count;
      anchor_ = clock_.cycles;
      return true;
    }
    case 0x004:
      base_ = v;
      anchor_ = clock_.cycles;
      return true;
    case 0xFB0: return true;  // LAR (lock access key): accepted, nothing is locked
    default: return false;
  }
}

}  // namespace sf::emu
