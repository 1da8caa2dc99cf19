#include "foot/image.h"

#include "foot/crc32.h"
#include "foot/hal.h"
#include "foot/le.h"

const char *foot_image_status_name(foot_image_status s) {
  switch (s) {
    case FOOT_IMAGE_OK: return "ok";
    case FOOT_IMAGE_NO_DESCRIPTOR: return "no_descriptor";
    case FOOT_IMAGE_WRONG_BOARD: return "wrong_board";
    case FOOT_IMAGE_BAD_SIZE: return "bad_size";
    case FOOT_IMAGE_TRUNCATED: return "truncated";
    case FOOT_IMAGE_BAD_VECTORS: return "bad_vectors";
    case FOOT_IMAGE_BAD_CRC: return "bad_crc";
  }
  return "?";
}

void foot_image_parse(const uint8_t head[FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES], foot_image_desc *desc,
                      uint32_t *initial_sp, uint32_t *reset_vector) {
  const uint8_t *d = head + FOOT_IMAGE_DESC_OFFSET;
  *initial_sp = foot_le32(head);
  *reset_vector = foot_le32(head + 4);
  desc->magic = foot_le32(d);
  desc->desc_version = foot_le16(d + 4);
  desc->desc_bytes = foot_le16(d + 6);
  desc->board_id = foot_le32(d + 8);
  desc->version = foot_le32(d + 12);
  desc->image_size = foot_le32(d + 16);
  desc->image_crc32 = foot_le32(d + 20);
  desc->build_id = foot_le32(d + 24);
  desc->reserved = foot_le32(d + 28);
}

foot_image_status foot_image_check_header(const foot_image_desc *desc, uint32_t initial_sp, uint32_t reset_vector,
                                          uint32_t bytes_present, uint32_t run_addr) {
  if (desc->magic != FOOT_IMAGE_MAGIC || desc->desc_version != FOOT_IMAGE_DESC_VERSION ||
      desc->desc_bytes != FOOT_IMAGE_DESC_BYTES) {
    return FOOT_IMAGE_NO_DESCRIPTOR;
  }
  if (desc->board_id != FOOT_IMAGE_BOARD_ID) return FOOT_IMAGE_WRONG_BOARD;
  if (desc->image_size < FOOT_IMAGE_MIN_BYTES || desc->image_size > FOOT_APP_SLOT_BYTES) {
    return FOOT_IMAGE_BAD_SIZE;
  }
  if (desc->image_size > bytes_present) return FOOT_IMAGE_TRUNCATED;
  /* The stack grows down from the initial SP: it must be a double-word aligned address in
   * SRAM (its end included). The reset handler must be Thumb code behind the descriptor. */
  if (initial_sp <= FOOT_SRAM_ADDR || initial_sp > FOOT_SRAM_ADDR + FOOT_SRAM_BYTES || (initial_sp & 7u) != 0u) {
    return FOOT_IMAGE_BAD_VECTORS;
  }
  uint32_t code = reset_vector & ~1u;
  if ((reset_vector & 1u) == 0u || code < run_addr + FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES ||
      code >= run_addr + desc->image_size) {
    return FOOT_IMAGE_BAD_VECTORS;
  }
  return FOOT_IMAGE_OK;
}

uint32_t foot_image_crc_update(uint32_t state, uint32_t offset, const uint8_t *data, uint32_t len) {
  static const uint8_t zeros[4] = {0, 0, 0, 0};
  uint32_t end = offset + len;
  const uint32_t f0 = FOOT_IMAGE_CRC_OFFSET, f1 = FOOT_IMAGE_CRC_OFFSET + 4u;
  if (end <= f0 || offset >= f1) return foot_crc32_update(state, data, len);
  if (offset < f0) state = foot_crc32_update(state, data, f0 - offset);
  uint32_t z0 = offset > f0 ? offset : f0, z1 = end < f1 ? end : f1;
  state = foot_crc32_update(state, zeros, z1 - z0);
  if (end > f1) state = foot_crc32_update(state, data + (f1 - offset), end - f1);
  return state;
}

foot_image_status foot_image_check(uint32_t addr, uint32_t bytes_present, uint32_t run_addr, foot_image_desc *desc) {
  uint8_t buf[256];
  if (bytes_present < FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES) return FOOT_IMAGE_TRUNCATED;
  foot_hal_flash_read(addr, buf, FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES);
  uint32_t sp, reset;
  foot_image_parse(buf, desc, &sp, &reset);
  foot_image_status st = foot_image_check_header(desc, sp, reset, bytes_present, run_addr);
  if (st != FOOT_IMAGE_OK) return st;
  uint32_t crc = FOOT_CRC32_INIT;
  for (uint32_t off = 0; off < desc->image_size;) {
    uint32_t n = desc->image_size - off;
    if (n > sizeof buf) n = sizeof buf;
    foot_hal_flash_read(addr + off, buf, n);
    crc = foot_image_crc_update(crc, off, buf, n);
    off += n;
  }
  return foot_crc32_final(crc) == desc->image_crc32 ? FOOT_IMAGE_OK : FOOT_IMAGE_BAD_CRC;
}
