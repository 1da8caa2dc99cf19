/* Firmware update transfer into the staging area (BOARD.md: 0x0804_0000, 254 KiB):
 * begin erases the pages the image needs, data chunks (<= 48 bytes, in order; every chunk
 * but the last a multiple of 8 bytes) are programmed as they arrive, commit verifies the
 * CRC-32 of the staged bytes in flash, a few KiB per tick. Installing a verified image is
 * the job of a bootloader, which is not part of this firmware.
 * Page erases block for the erase time (~22 ms per page on silicon, below the watchdog
 * timeout): an update is a maintenance operation, run it with the foot idle. */
#ifndef FOOT_FW_UPDATE_H
#define FOOT_FW_UPDATE_H

#include <stdbool.h>
#include <stdint.h>

#define FOOT_FW_STAGING_ADDR 0x08040000u
#define FOOT_FW_STAGING_BYTES (254u * 1024u)
#define FOOT_FW_CHUNK_MAX 48u
#define FOOT_FW_VERIFY_BYTES_PER_TICK 4096u

typedef enum {
  FOOT_FW_IDLE = 0, FOOT_FW_RECEIVING = 1, FOOT_FW_VERIFIED = 2, FOOT_FW_ERROR = 3, FOOT_FW_ABORTED = 4,
} foot_fw_state;

typedef enum {
  FOOT_FW_ERR_NONE = 0, FOOT_FW_ERR_BAD_OFFSET = 1, FOOT_FW_ERR_TOO_LARGE = 2,
  FOOT_FW_ERR_FLASH = 3, FOOT_FW_ERR_CRC_MISMATCH = 4, FOOT_FW_ERR_NOT_STARTED = 5,
} foot_fw_error;

typedef struct {
  foot_fw_state state;
  foot_fw_error error;
  uint32_t image_size, image_crc32, next_offset;
  bool verifying;
  uint32_t verify_offset, crc_state;
  bool status_due; /* a FwUpdateStatus should go out (verification finished) */
} foot_fw_update;

void foot_fw_init(foot_fw_update *u);
void foot_fw_begin(foot_fw_update *u, uint32_t image_size, uint32_t image_crc32);
void foot_fw_data(foot_fw_update *u, uint32_t offset, const uint8_t *data, uint8_t length);
void foot_fw_commit(foot_fw_update *u);
void foot_fw_abort(foot_fw_update *u);
/* Continues a running verification; called once per tick. */
void foot_fw_tick(foot_fw_update *u);

#endif
