// CRCs the emulated hardware computes: CRC-16/CCITT-FALSE (ADS131M06 frames, CRC_TYPE = 0)
// and CRC-32/IEEE (the config page, as firmware/BOARD.md defines it).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sf::emu {

inline uint16_t crc16_ccitt(const uint8_t* data, size_t len, uint16_t crc = 0xFFFF) {
  for (size_t i = 0; i < len; ++i) {
    crc ^= static_cast<uint16_t>(data[i] << 8);
    for (int b = 0; b < 8; ++b) crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x1021)
                                                     : static_cast<uint16_t>(crc << 1);
  }
  return crc;
}

// CRC-16/ANSI (poly 0x8005, init 0xFFFF, not reflected): ADS131M06 with CRC_TYPE = 1.
inline uint16_t crc16_ansi(const uint8_t* data, size_t len, uint16_t crc = 0xFFFF) {
  for (size_t i = 0; i < len; ++i) {
    crc ^= static_cast<uint16_t>(data[i] << 8);
    for (int b = 0; b < 8; ++b) crc = (crc & 0x8000) ? static_cast<uint16_t>((crc << 1) ^ 0x8005)
                                                     : static_cast<uint16_t>(crc << 1);
  }
  return crc;
}

inline uint32_t crc32_ieee(const uint8_t* data, size_t len) {
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < len; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
  }
  return ~crc;
}

}  // namespace sf::emu
