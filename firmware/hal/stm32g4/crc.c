/* stm32g4 port: CRC-16/CCITT-FALSE on the CRC calculation unit (RM0440 15), for the E2E
 * CRC of every frame and the ADS131M06's frame CRC. Polynomial 0x1021, 16-bit, no
 * reflection; each call loads the running value as INIT, so a CRC can be continued over
 * pieces. Four bytes go in per 32-bit write (byte-swapped: the unit shifts in the most
 * significant byte first, memory holds the first byte lowest), the tail byte by byte; the
 * unit stalls a write that comes before the previous computation is done. ~1 cycle per byte
 * instead of ~10 for the table-driven software CRC. */
#include <string.h>

#include "foot/hal.h"
#include "regs.h"
#include "stm32g4_internal.h"

void foot_stm32g4_crc_init(void) { CRC_POL = 0x1021u; }

uint16_t foot_hal_crc16_ccitt(uint16_t crc, const uint8_t *data, size_t len) {
  CRC_INIT = crc;
  CRC_CR = CRC_CR_POLYSIZE_16 | CRC_CR_RESET; /* DR = INIT */
  size_t i = 0;
  for (; i + 4u <= len; i += 4u) {
    uint32_t w;
    memcpy(&w, data + i, 4u);
    CRC_DR32 = __builtin_bswap32(w);
  }
  for (; i < len; ++i) CRC_DR8 = data[i];
  return (uint16_t)CRC_DR32;
}
