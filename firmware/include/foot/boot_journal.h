/* The install journal shared by the bootloader and the application (firmware/BOARD.md
 * "Flash layout", firmware/boot/README.md). Four flash pages of 8-byte records, appended
 * one double word at a time and erased only when the next update begins (page 0 first, so
 * a cut erase can never leave a stale session behind a valid first record):
 *
 *   byte 0  type      (foot_jrec_type)
 *   byte 1  a         REQUEST: 0; STEP / SWAP_DONE: pass (0 install, 1 revert)
 *   byte 2  b (u16)   REQUEST: pages to swap; STEP: step index (3 per page)
 *   byte 4  check     CRC-32 of bytes 0..3 and the record's index (u16), little-endian
 *
 * Record 0 is the install request: without a valid one there is no session (phase idle).
 * A record whose double-word program was cut reads as garbage and fails its check: it is
 * skipped, and the next record goes behind it. A swap step is recorded only after it is
 * done, and each step can be redone from what the previous steps left, so a power cut at
 * any instant either repeats the step it cut or finds it recorded. */
#ifndef FOOT_BOOT_JOURNAL_H
#define FOOT_BOOT_JOURNAL_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/hal.h"

#define FOOT_STAGING_ADDR 0x08040000u
#define FOOT_SCRATCH_ADDR 0x0807C800u /* one page: the swap's third hand */
#define FOOT_JOURNAL_ADDR 0x0807D000u
#define FOOT_JOURNAL_PAGES 4u
#define FOOT_JOURNAL_RECORDS (FOOT_JOURNAL_PAGES * FOOT_FLASH_PAGE_BYTES / 8u)
/* Boots of a new image that did not confirm itself before it is replaced by the old one. */
#define FOOT_BOOT_MAX_TRIALS 3u
#define FOOT_SWAP_STEPS_PER_PAGE 3u

typedef enum {
  FOOT_JREC_REQUEST = 0x51,   /* the application: install the verified staged image */
  FOOT_JREC_STEP = 0x52,      /* the bootloader: swap step b of pass a is done */
  FOOT_JREC_SWAP_DONE = 0x53, /* the bootloader: pass a is complete */
  FOOT_JREC_TRIAL = 0x54,     /* the bootloader: boots the unconfirmed new image once more */
  FOOT_JREC_CONFIRM = 0x55,   /* the application: the new image works (host, or healthy) */
} foot_jrec_type;

typedef enum {
  FOOT_PHASE_IDLE = 0,       /* no session: the slot's image runs (confirmed) */
  FOOT_PHASE_INSTALLING = 1, /* swap of the staged image into the slot under way */
  FOOT_PHASE_TRIAL = 2,      /* new image in the slot, not confirmed yet */
  FOOT_PHASE_CONFIRMED = 3,  /* new image confirmed */
  FOOT_PHASE_REVERTING = 4,  /* swap back to the previous image under way */
  FOOT_PHASE_REVERTED = 5,   /* previous image back in the slot */
} foot_boot_phase;

typedef struct {
  bool session;           /* record 0 is a valid install request */
  uint16_t pages;         /* pages the swap exchanges */
  uint16_t steps_done[2]; /* swap steps done, pass 0 (install) and 1 (revert) */
  bool swap_done[2];
  uint8_t trials; /* unconfirmed boots of the new image */
  bool confirmed;
  uint16_t next_free;   /* index behind the last record written */
  uint16_t bad_records; /* records whose write was cut */
} foot_journal;

void foot_journal_scan(foot_journal *j);
foot_boot_phase foot_journal_phase(const foot_journal *j);
const char *foot_boot_phase_name(foot_boot_phase p);
/* Appends a record (re-scans nothing); a record that fails to program is skipped and the
 * next index is tried. FOOT_HAL_HW_ERROR: the journal is full or the flash fails. */
foot_hal_status foot_journal_append(foot_journal *j, foot_jrec_type type, uint8_t a, uint16_t b);
uint32_t foot_journal_page_addr(uint32_t page);
/* Pages a swap between the slot image of old_bytes and a staged image of new_bytes needs. */
uint16_t foot_journal_pages_for(uint32_t old_bytes, uint32_t new_bytes);

#endif
