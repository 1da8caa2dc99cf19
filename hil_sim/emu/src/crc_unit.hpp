// CRC calculation unit (RM0440 15): programmable polynomial of 7, 8, 16 or 32 bits, initial
// value, input bit reversal (by byte, half-word or word) and output reversal; data written
// to DR as 8-, 16- or 32-bit accesses is shifted in MSB first, one access per item, and DR
// reads back the CRC. A computation takes 1, 2 or 4 AHB cycles for 8, 16 or 32 bits; an
// access to DR before the previous one is done stalls the core until it is (the virtual
// clock moves on), as the AHB bus does on silicon.
#pragma once

#include <array>
#include <cstdint>

#include "mmio.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

constexpr uint32_t kCrcBase = 0x40023000;

class CrcUnit : public Peripheral {
 public:
  explicit CrcUnit(VirtualClock &clock) : clock_(clock) {}
  const char *name() const override { return "CRC"; }
  bool read(uint32_t offset, unsigned size, uint32_t &value) override;
  bool write(uint32_t offset, unsigned size, uint32_t value) override;
  void reset() override;

 private:
  unsigned poly_bits() const;
  void feed(uint32_t data, unsigned bits);
  void wait_done();

  VirtualClock &clock_;
  uint32_t crc_ = 0xFFFFFFFFu, idr_ = 0, cr_ = 0, init_ = 0xFFFFFFFFu, pol_ = 0x04C11DB7u;
  uint64_t busy_until_ = 0;
  // Byte table for the polynomial in use (8, 16 or 32 bits), rebuilt when it changes; a
  // 7-bit polynomial is shifted in bit by bit.
  std::array<uint32_t, 256> table_{};
  uint32_t table_poly_ = 0;
  unsigned table_bits_ = 0;
};

}  // namespace sf::emu
