// GPIO ports A, B, C (RM0440 9.4): mode, output data, set/reset, pull and alternate-function
// registers. Pin levels: an output pin drives its ODR bit; any other pin reads the external
// input (the board model) or, if nothing drives it, its pull (the chip-select and reset
// lines have pull-ups on the board, so undriven reads 1). Output level changes are reported
// to the board, which routes chip selects and the ADC reset line.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "mmio.hpp"

namespace sf::emu {

constexpr uint32_t kGpioBase = 0x48000000;
constexpr uint32_t kGpioPortStride = 0x400;

enum class Port { a = 0, b = 1, c = 2 };

class Gpio : public WordPeripheral {
 public:
  // (port, pins whose level changed, new levels of the port)
  using PinsChanged = std::function<void(Port, uint16_t changed, uint16_t levels)>;
  // Level an external device drives on an input pin: 0, 1, or -1 when it does not drive it.
  using ExternalLevel = std::function<int(Port, unsigned pin)>;

  Gpio(PinsChanged on_change, ExternalLevel external)
      : on_change_(std::move(on_change)), external_(std::move(external)) {
    reset();
  }
  const char *name() const override { return "GPIO"; }
  void reset() override;

  uint16_t levels(Port port) const;
  bool level(Port port, unsigned pin) const { return (levels(port) >> pin) & 1u; }
  unsigned mode(Port port, unsigned pin) const { return (regs_[idx(port)].moder >> (2 * pin)) & 3u; }
  unsigned alternate(Port port, unsigned pin) const;
  // Pin is in alternate-function mode with this AF number.
  bool is_af(Port port, unsigned pin, unsigned af) const { return mode(port, pin) == 2 && alternate(port, pin) == af; }

 protected:
  bool read_word(uint32_t offset, uint32_t &value) override;
  bool write_word(uint32_t offset, uint32_t value) override;

 private:
  struct Regs {
    uint32_t moder, otyper, ospeedr, pupdr, odr, lckr, afrl, afrh;
  };
  static unsigned idx(Port p) { return static_cast<unsigned>(p); }
  void update(Port port, const std::function<void(Regs &)> &change);

  PinsChanged on_change_;
  ExternalLevel external_;
  std::array<Regs, 3> regs_{};
};

}  // namespace sf::emu
