/* CRC-32 IEEE 802.3 / zlib (poly 0x04C11DB7 reflected, init and xorout 0xFFFFFFFF), used by
 * the config page and the firmware update image. Incremental: start with
 * FOOT_CRC32_INIT, feed chunks, finish with foot_crc32_final(). */
#ifndef FOOT_CRC32_H
#define FOOT_CRC32_H

#include <stddef.h>
#include <stdint.h>

#define FOOT_CRC32_INIT 0xFFFFFFFFu

uint32_t foot_crc32_update(uint32_t state, const uint8_t *data, size_t len);
static inline uint32_t foot_crc32_final(uint32_t state) { return state ^ 0xFFFFFFFFu; }
static inline uint32_t foot_crc32(const uint8_t *data, size_t len) {
  return foot_crc32_final(foot_crc32_update(FOOT_CRC32_INIT, data, len));
}

#endif
