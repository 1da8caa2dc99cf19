// What a sensor on an SPI bus sees: chip-select edges and byte exchanges (MSB first).
#pragma once

#include <cstdint>

namespace sf::emu {

struct SpiLine {
  unsigned mode = 0;    // SPI mode 0..3 = CPOL * 2 + CPHA
  double sck_hz = 0.0;  // serial clock of this byte
};

class SpiSlave {
 public:
  virtual ~SpiSlave() = default;
  virtual void select(uint64_t now_cycles) = 0;    // chip select fell
  virtual void deselect(uint64_t now_cycles) = 0;  // chip select rose
  // One byte while selected: returns the MISO byte shifted out during the MOSI byte.
  virtual uint8_t exchange(uint8_t mosi, const SpiLine &line, uint64_t now_cycles) = 0;
};

}  // namespace sf::emu
