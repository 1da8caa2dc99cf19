#include "gpio.hpp"

namespace sf::emu {

void Gpio::reset() {
  // Reset values, RM0440 9.4.1-9.4.12: PA13/PA14 (SWD) and PB3/PB4 are in AF mode after reset.
  regs_[0] = {0xABFFFFFFu, 0, 0x0C000000u, 0x64000000u, 0, 0, 0, 0};
  regs_[1] = {0xFFFFFEBFu, 0, 0, 0x00000100u, 0, 0, 0, 0};
  regs_[2] = {0xFFFFFFFFu, 0, 0, 0, 0, 0, 0, 0};
}

unsigned Gpio::alternate(Port port, unsigned pin) const {
  const Regs &r = regs_[idx(port)];
  return pin < 8 ? (r.afrl >> (4 * pin)) & 0xFu : (r.afrh >> (4 * (pin - 8))) & 0xFu;
}

uint16_t Gpio::levels(Port port) const {
  const Regs &r = regs_[idx(port)];
  uint16_t out = 0;
  for (unsigned pin = 0; pin < 16; ++pin) {
    const unsigned m = (r.moder >> (2 * pin)) & 3u;
    int level;
    if (m == 1) {
      level = (r.odr >> pin) & 1u;
    } else {
      level = external_(port, pin);
      if (level < 0) level = ((r.pupdr >> (2 * pin)) & 3u) == 2 ? 0 : 1;  // pull-down or pulled up
    }
    out = static_cast<uint16_t>(out | (level ? 1u << pin : 0u));
  }
  return out;
}

void Gpio::update(Port port, const std::function<void(Regs &)> &change) {
  const uint16_t before = levels(port);
  change(regs_[idx(port)]);
  const uint16_t after = levels(port);
  if (before != after) on_change_(port, static_cast<uint16_t>(before ^ after), after);
}

bool Gpio::read_word(uint32_t offset, uint32_t &v) {
  const unsigned p = offset / kGpioPortStride;
  if (p > 2) return false;
  const Regs &r = regs_[p];
  switch (offset % kGpioPortStride) {
    case 0x00: v = r.moder; return true;
    case 0x04: v = r.otyper; return true;
    case 0x08: v = r.ospeedr; return true;
    case 0x0C: v = r.pupdr; return true;
    case 0x10: v = levels(static_cast<Port>(p)); return true;
    case 0x14: v = r.odr; return true;
    case 0x18: v = 0; return true;  // BSRR is write-only
    case 0x1C: v = r.lckr; return true;
    case 0x20: v = r.afrl; return true;
    case 0x24: v = r.afrh; return true;
    case 0x28: v = 0; return true;  // BRR is write-only
    default: return false;
  }
}

bool Gpio::write_word(uint32_t offset, uint32_t v) {
  const unsigned p = offset / kGpioPortStride;
  if (p > 2) return false;
  const auto port = static_cast<Port>(p);
  switch (offset % kGpioPortStride) {
    case 0x00: update(port, [v](Regs &r) { r.moder = v; }); return true;
    case 0x04: regs_[p].otyper = v & 0xFFFFu; return true;
    case 0x08: regs_[p].ospeedr = v; return true;
    case 0x0C: update(port, [v](Regs &r) { r.pupdr = v; }); return true;
    case 0x10: return true;  // IDR is read-only: the write has no effect on silicon either
    case 0x14: update(port, [v](Regs &r) { r.odr = v & 0xFFFFu; }); return true;
    case 0x18:  // BSRR: set bits 0-15, reset bits 16-31 (set wins)
      update(port, [v](Regs &r) { r.odr = ((r.odr & ~(v >> 16)) | v) & 0xFFFFu; });
      return true;
    case 0x1C: regs_[p].lckr = v & 0x1FFFFu; return true;
    case 0x20: regs_[p].afrl = v; return true;
    case 0x24: regs_[p].afrh = v; return true;
    case 0x28: update(port, [v](Regs &r) { r.odr &= ~(v & 0xFFFFu); }); return true;
    default: return false;
  }
}

}  // namespace sf::emu
