/* Firmware update transfer into the staging area (BOARD.md: 0x0804_0000, as large as the
 * application slot, 224 KiB): begin erases the pages the image needs, data chunks (<= 48
 * bytes, in order; every chunk but the last a multiple of 8 bytes) are programmed as they
 * arrive, commit verifies the CRC-32 of the staged bytes in flash, a few KiB per tick, and
 * then the staged image as the bootloader will (foot/image.h: descriptor, board, size,
 * vectors, its own CRC-32) and the downgrade policy. install erases the journal
 * (foot/boot_journal.h), writes the install request and reboots into the bootloader, which
 * swaps the image in; confirm marks a new image good (it also confirms itself when healthy).
 * The erase runs in the background, one page after the other (~22 ms each on silicon; a
 * page is started on the tick after the previous one finished), while the loop keeps
 * running: FootState keeps streaming through an update begin. Bank 2 is erased while the
 * core runs from bank 1 (read-while-write); nothing reads bank 2 until the erase is done.
 * State `erasing` until then, `receiving` (a status frame says so) once it is. */
#ifndef FOOT_FW_UPDATE_H
#define FOOT_FW_UPDATE_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/boot_journal.h"
#include "foot/image.h"
#include "sf/protocol.h"

#define FOOT_FW_STAGING_ADDR FOOT_STAGING_ADDR
#define FOOT_FW_STAGING_BYTES FOOT_APP_SLOT_BYTES
#define FOOT_FW_CHUNK_MAX 48u
#define FOOT_FW_VERIFY_BYTES_PER_TICK 4096u

/* The receiver's state and error codes are the protocol's (FwUpdateStatus State / Error in
 * protocol/sf_protocol.yaml). Here: INSTALLING = the journal erased and the install request
 * written, the reboot follows; REPEATED = a chunk below NextOffset (already written);
 * WRONG_BOARD = the image's descriptor names another board; TRUNCATED = fewer bytes than the
 * descriptor says; NOT_APPLICATION = no descriptor, an impossible size or no vector table;
 * DOWNGRADE = older than the running version, not allowed in begin; IMAGE_CRC = the image's
 * own CRC-32 does not match its descriptor; UNCONFIRMED = the running image is on trial:
 * confirm it first. */
typedef sf_fw_state_t foot_fw_state;
typedef sf_fw_error_t foot_fw_error;

/* A new image confirms itself after this long with its sensors healthy. */
#define FOOT_FW_CONFIRM_HEALTHY_MS 5000u

typedef struct {
  foot_fw_state state;
  foot_fw_error error;
  uint32_t image_size, image_crc32, next_offset;
  bool verifying;
  uint32_t verify_offset, crc_state;
  bool status_due;                  /* a FwUpdateStatus should go out (erase or verification finished) */
  uint32_t erase_offset;            /* next staging page to erase (while ERASING) */
  bool erase_active;                /* a page erase runs in the background (kept across begin/abort) */
  bool erase_stale;                 /* ... and it belongs to an earlier transfer */
  uint32_t erase_ticks;             /* ticks the erase took (begin to receiving), for diagnostics */
  uint32_t erase_base, erase_bytes; /* what the running erase clears: staging or journal */
  uint32_t image_state;             /* CRC-32 state of the staged image, its own CRC field read as zero */
  bool allow_downgrade;
  uint32_t running_version;  /* major << 16 | minor << 8 | patch of this firmware */
  uint32_t running_build_id; /* from this firmware's descriptor in flash */
  foot_boot_phase phase;     /* of the running image, from the journal at start-up */
  bool reboot_due;           /* install request written: reboot once the status is out */
} foot_fw_update;

/* Reads the journal: the running image's phase (a trial image must confirm itself). */
void foot_fw_init(foot_fw_update *u);
/* The bootloader's transfer (it serves only when no image in either slot may run): begin is
 * never refused as unconfirmed, any version is accepted (nothing runs to downgrade from). */
void foot_fw_init_bootloader(foot_fw_update *u);
void foot_fw_begin(foot_fw_update *u, uint32_t image_size, uint32_t image_crc32, bool allow_downgrade);
/* Verified image: erase the journal, write the install request, then reboot_due. */
void foot_fw_install(foot_fw_update *u);
/* Marks a trial image good (host command, or healthy for FOOT_FW_CONFIRM_HEALTHY_MS). */
foot_hal_status foot_fw_confirm(foot_fw_update *u);
void foot_fw_data(foot_fw_update *u, uint32_t offset, const uint8_t *data, uint8_t length);
void foot_fw_commit(foot_fw_update *u);
void foot_fw_abort(foot_fw_update *u);
/* Continues a running erase (one page at a time) or verification; called once per tick.
 * flash_free: no other flash operation runs (a new page erase is started only then). */
void foot_fw_tick(foot_fw_update *u, bool flash_free);

#endif
