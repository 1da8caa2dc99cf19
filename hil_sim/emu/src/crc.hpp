// CRCs the emulated hardware computes: CRC-16/CCITT-FALSE (ADS131M06 frames, CRC_TYPE = 0)
// and CRC-32/IEEE (the config page, as firmware/BOARD.md defines it).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sf::emu {

// The sensor models compute their CRCs with their own code on purpose: sharing the firmware's
// implementation would hide a bug in it from every test that runs the firmware against them.
// MSB-first CRC-16 with init 0xFFFF, no reflection, no final xor, for a given polynomial.
inline uint16_t crc16_msb_first(const uint8_t *data, size_t len, uint16_t poly, uint16_t crc) {
  for (size_t i = 0; i < len; ++i) {
    crc ^= static_cast<uint16_t>(data[i] << 8);
    for (int b = 0; b < 8; ++b)
      crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ poly) : static_cast<uint16_t>(crc << 1);
  }
  return crc;
}

// CRC-16/CCITT-FALSE (poly 0x1021): ADS131M06 with CRC_TYPE = 0.
inline uint16_t crc16_ccitt(const uint8_t *data, size_t len, uint16_t crc = 0xFFFF) {
  return crc16_msb_first(data, len, 0x1021, crc);
}

// CRC-16/ANSI (poly 0x8005, init 0xFFFF, not reflected): ADS131M06 with CRC_TYPE = 1.
inline uint16_t crc16_ansi(const uint8_t *data, size_t len, uint16_t crc = 0xFFFF) {
  return crc16_msb_first(data, len, 0x8005, crc);
}

inline uint32_t crc32_ieee(const uint8_t *data, size_t len) {
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < len; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
  }
  return ~crc;
}

}  // namespace sf::emu
