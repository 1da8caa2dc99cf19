/* The bootloader's foot_crc32_update (foot/crc32.h): the same CRC-32 as src/crc32.c, on the
 * CRC calculation unit (RM0440 14: 32-bit polynomial 0x04C11DB7, input reversed by word,
 * output reversed), one 32-bit write per word. The image check before every jump reads the
 * whole image, and each byte of it delays the application's start. The running state is
 * the reflected CRC register of the software version: bit-reversed into INIT to go on. */
#include "foot/crc32.h"
#include "regs.h"

#define CRC_CR_REV_IN_WORD (3u << 5)
#define CRC_CR_REV_OUT (1u << 7)

static uint32_t rbit(uint32_t v) {
  uint32_t r;
  __asm volatile("rbit %0, %1" : "=r"(r) : "r"(v));
  return r;
}

uint32_t foot_crc32_update(uint32_t state, const uint8_t *data, size_t len) {
  RCC_AHB1ENR |= RCC_AHB1ENR_CRCEN;
  CRC_POL = 0x04C11DB7u;
  CRC_INIT = rbit(state);
  CRC_CR = CRC_CR_REV_IN_WORD | CRC_CR_REV_OUT | CRC_CR_RESET; /* POLYSIZE 0: 32 bit */
  for (; len >= 4u; len -= 4u, data += 4) {
    CRC_DR32 = (uint32_t)data[0] | ((uint32_t)data[1] << 8) | ((uint32_t)data[2] << 16) | ((uint32_t)data[3] << 24);
  }
  for (; len > 0u; --len) CRC_DR8 = *data++;
  uint32_t crc = CRC_DR32;
  CRC_POL = 0x1021u; /* the frames' CRC-16 (hal/stm32g4/crc.c) sets it only at start-up */
  return crc;
}
