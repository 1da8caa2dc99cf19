#include "foot/fw_update.h"

#include <string.h>

#include "foot/crc32.h"
#include "foot/hal.h"

void foot_fw_init(foot_fw_update *u) { memset(u, 0, sizeof *u); }

static void fail(foot_fw_update *u, foot_fw_error e) {
  u->state = FOOT_FW_ERROR;
  u->error = e;
  u->verifying = false;
}

void foot_fw_begin(foot_fw_update *u, uint32_t image_size, uint32_t image_crc32) {
  foot_fw_init(u);
  if (image_size == 0u || image_size > FOOT_FW_STAGING_BYTES) return fail(u, FOOT_FW_ERR_TOO_LARGE);
  for (uint32_t off = 0; off < image_size; off += FOOT_FLASH_PAGE_BYTES) {
    foot_hal_watchdog_kick(); /* each erase blocks for a page erase time */
    if (foot_hal_flash_erase_page(FOOT_FW_STAGING_ADDR + off) != FOOT_HAL_OK) {
      return fail(u, FOOT_FW_ERR_FLASH);
    }
  }
  u->image_size = image_size;
  u->image_crc32 = image_crc32;
  u->state = FOOT_FW_RECEIVING;
}

void foot_fw_data(foot_fw_update *u, uint32_t offset, const uint8_t *data, uint8_t length) {
  if (u->state != FOOT_FW_RECEIVING) {
    u->error = FOOT_FW_ERR_NOT_STARTED;
    return;
  }
  /* Out-of-order or repeated chunks are refused without changing state: the status reply
   * carries NextOffset, so the host resends from there. */
  if (offset != u->next_offset || length == 0u || length > FOOT_FW_CHUNK_MAX) {
    u->error = FOOT_FW_ERR_BAD_OFFSET;
    return;
  }
  if (offset + length > u->image_size) return fail(u, FOOT_FW_ERR_TOO_LARGE);
  bool last = offset + length == u->image_size;
  if (!last && length % 8u != 0u) { /* the next chunk would not be double-word aligned */
    u->error = FOOT_FW_ERR_BAD_OFFSET;
    return;
  }
  if (foot_hal_flash_program(FOOT_FW_STAGING_ADDR + offset, data, length) != FOOT_HAL_OK) {
    return fail(u, FOOT_FW_ERR_FLASH);
  }
  u->error = FOOT_FW_ERR_NONE;
  u->next_offset += length;
}

void foot_fw_commit(foot_fw_update *u) {
  if (u->state != FOOT_FW_RECEIVING) {
    u->error = FOOT_FW_ERR_NOT_STARTED;
    return;
  }
  if (u->next_offset != u->image_size) {
    u->error = FOOT_FW_ERR_BAD_OFFSET;
    return;
  }
  u->verifying = true;
  u->verify_offset = 0;
  u->crc_state = FOOT_CRC32_INIT;
}

void foot_fw_abort(foot_fw_update *u) {
  foot_fw_init(u);
  u->state = FOOT_FW_ABORTED;
}

void foot_fw_tick(foot_fw_update *u) {
  if (!u->verifying) return;
  uint8_t buf[256];
  uint32_t end = u->verify_offset + FOOT_FW_VERIFY_BYTES_PER_TICK;
  if (end > u->image_size) end = u->image_size;
  while (u->verify_offset < end) {
    uint32_t n = end - u->verify_offset;
    if (n > sizeof buf) n = sizeof buf;
    foot_hal_flash_read(FOOT_FW_STAGING_ADDR + u->verify_offset, buf, n);
    u->crc_state = foot_crc32_update(u->crc_state, buf, n);
    u->verify_offset += n;
  }
  if (u->verify_offset < u->image_size) return;
  u->verifying = false;
  u->status_due = true;
  if (foot_crc32_final(u->crc_state) == u->image_crc32) {
    u->state = FOOT_FW_VERIFIED;
    u->error = FOOT_FW_ERR_NONE;
  } else {
    fail(u, FOOT_FW_ERR_CRC_MISMATCH);
  }
}
