/* Test images for the bootloader and update tests: a synthetic application (vector table,
 * stamped descriptor, seeded body) written straight into the native flash array. */
#ifndef FOOT_TEST_BOOT_IMAGES_H
#define FOOT_TEST_BOOT_IMAGES_H

#include <stdint.h>
#include <string.h>

#include "foot/crc32.h"
#include "foot/image.h"
#include "foot/le.h"
#include "foot_native.h"

/* Fills in size, CRC-32 (build ID: a seeded value) of the image in buf. */
static inline void test_image_stamp(uint8_t *buf, uint32_t size, uint32_t build_id) {
  uint8_t *d = buf + FOOT_IMAGE_DESC_OFFSET;
  foot_put_le32(d + 16, size);
  foot_put_le32(d + 20, 0);
  foot_put_le32(d + 24, build_id);
  foot_put_le32(d + 20, foot_crc32(buf, size));
}

/* A valid application of size bytes for the slot, version, body from seed, into buf. */
static inline void test_image_make(uint8_t *buf, uint32_t size, uint32_t version, uint32_t seed) {
  uint32_t x = seed * 2654435761u + 7u;
  for (uint32_t i = 0; i < size; ++i) {
    x = x * 1664525u + 1013904223u;
    buf[i] = (uint8_t)(x >> 24);
  }
  foot_put_le32(buf, FOOT_SRAM_ADDR + 0x6000u); /* initial SP */
  /* reset handler (Thumb): right behind the descriptor */
  foot_put_le32(buf + 4, FOOT_APP_ADDR + FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES + 1u);
  uint8_t *d = buf + FOOT_IMAGE_DESC_OFFSET;
  foot_put_le32(d, FOOT_IMAGE_MAGIC);
  foot_put_le16(d + 4, FOOT_IMAGE_DESC_VERSION);
  foot_put_le16(d + 6, FOOT_IMAGE_DESC_BYTES);
  foot_put_le32(d + 8, FOOT_IMAGE_BOARD_ID);
  foot_put_le32(d + 12, version);
  foot_put_le32(d + 28, 0);
  test_image_stamp(buf, size, seed);
}

/* Writes the image at addr in the native flash (bypassing the HAL's write rules). */
static inline void test_image_put(uint32_t addr, uint32_t size, uint32_t version, uint32_t seed) {
  static uint8_t buf[FOOT_APP_SLOT_BYTES];
  test_image_make(buf, size, version, seed);
  memcpy(foot_native_flash(addr), buf, size);
}

#endif
