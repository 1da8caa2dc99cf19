#include "foot/fw_update.h"

#include <string.h>

#include "foot/crc32.h"
#include "foot/hal.h"

#define RUNNING_VERSION ((FOOT_FW_VERSION_MAJOR << 16) | (FOOT_FW_VERSION_MINOR << 8) | FOOT_FW_VERSION_PATCH)

static foot_boot_phase read_phase(void) {
  foot_journal j;
  foot_journal_scan(&j);
  return foot_journal_phase(&j);
}

static void clear(foot_fw_update *u) {
  foot_boot_phase phase = u->phase;
  uint32_t build_id = u->running_build_id, version = u->running_version;
  memset(u, 0, sizeof *u);
  u->phase = phase;
  u->running_build_id = build_id;
  u->running_version = version;
}

static foot_image_desc own_descriptor(void) {
  uint8_t head[FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES];
  foot_hal_flash_read(FOOT_APP_ADDR, head, sizeof head);
  foot_image_desc own;
  uint32_t sp, reset;
  foot_image_parse(head, &own, &sp, &reset);
  return own;
}

void foot_fw_init(foot_fw_update *u) {
  u->phase = read_phase();
  /* The version and build ID are those of the descriptor the bootloader checked (the build
   * stamps it from the same version numbers); without one (native tests) the compiled ones. */
  foot_image_desc own = own_descriptor();
  bool described = own.magic == FOOT_IMAGE_MAGIC;
  u->running_build_id = described ? own.build_id : 0u;
  u->running_version = described ? own.version : RUNNING_VERSION;
  clear(u);
}

void foot_fw_init_bootloader(foot_fw_update *u) {
  foot_fw_init(u);
  /* The bootloader serves only when neither the slot nor the staging slot holds an image it
   * may run (boot_flow.c): nothing to keep for a way back, nothing running to downgrade. */
  u->phase = FOOT_PHASE_IDLE;
  u->running_version = 0u;
  u->running_build_id = 0u;
}

/* Resets the transfer but remembers an erase still running in the flash controller: it is
 * polled to its end before the next one starts. */
static void restart(foot_fw_update *u) {
  bool erasing = u->erase_active;
  clear(u);
  u->erase_active = u->erase_stale = erasing;
}

static void fail(foot_fw_update *u, foot_fw_error e) {
  u->state = SF_FW_STATE_ERROR;
  u->error = e;
  u->verifying = false;
}

static bool on_trial(const foot_fw_update *u) {
  return u->phase == FOOT_PHASE_TRIAL || u->phase == FOOT_PHASE_INSTALLING || u->phase == FOOT_PHASE_REVERTING;
}

void foot_fw_begin(foot_fw_update *u, uint32_t image_size, uint32_t image_crc32, bool allow_downgrade) {
  restart(u);
  /* The staging area holds the previous image of a trial: it is the way back. */
  if (on_trial(u)) return fail(u, SF_FW_ERROR_UNCONFIRMED);
  if (image_size == 0u || image_size > FOOT_FW_STAGING_BYTES) return fail(u, SF_FW_ERROR_TOO_LARGE);
  u->image_size = image_size;
  u->image_crc32 = image_crc32;
  u->allow_downgrade = allow_downgrade;
  u->erase_base = FOOT_FW_STAGING_ADDR;
  u->erase_bytes = image_size;
  u->state = SF_FW_STATE_ERASING; /* foot_fw_tick erases the pages, one at a time */
}

/* Pages swapped by the install: the larger of the slot's image and the new one (a slot
 * without a descriptor, as the bootloader may find it, holds nothing worth keeping). */
static uint16_t install_pages(const foot_fw_update *u) {
  foot_image_desc own = own_descriptor();
  bool described = own.magic == FOOT_IMAGE_MAGIC;
  uint32_t own_bytes = !described ? 0u : own.image_size <= FOOT_APP_SLOT_BYTES ? own.image_size : FOOT_APP_SLOT_BYTES;
  return foot_journal_pages_for(own_bytes, u->image_size);
}

/* The journal is erased: write the install request; the reboot follows the status. */
static void request_install(foot_fw_update *u) {
  foot_journal j;
  foot_journal_scan(&j);
  if (j.next_free != 0u || foot_journal_append(&j, FOOT_JREC_REQUEST, 0, install_pages(u)) != FOOT_HAL_OK) {
    fail(u, SF_FW_ERROR_FLASH);
  } else {
    u->reboot_due = true;
  }
  u->status_due = true;
}

/* One step of the background erase: poll the running page, start the next one. */
static void erase_step(foot_fw_update *u, bool flash_free) {
  bool erasing = u->state == SF_FW_STATE_ERASING || (u->state == SF_FW_STATE_INSTALLING && !u->reboot_due);
  if (u->erase_active) {
    foot_hal_status st = foot_hal_flash_poll();
    if (st == FOOT_HAL_BUSY) return;
    u->erase_active = false;
    bool stale = u->erase_stale; /* the erase of an earlier, aborted or restarted transfer */
    u->erase_stale = false;
    if (!stale && erasing) {
      if (st != FOOT_HAL_OK) {
        fail(u, SF_FW_ERROR_FLASH);
        u->status_due = true;
        return;
      }
      u->erase_offset += FOOT_FLASH_PAGE_BYTES;
    }
  }
  if (!erasing) return;
  if (!flash_free) return; /* another erase (a config save) runs: wait for it */
  if (u->erase_offset >= u->erase_bytes) {
    if (u->state == SF_FW_STATE_INSTALLING) return request_install(u);
    u->state = SF_FW_STATE_RECEIVING;
    u->status_due = true;
    return;
  }
  if (foot_hal_flash_erase_start(u->erase_base + u->erase_offset) != FOOT_HAL_OK) {
    fail(u, SF_FW_ERROR_FLASH);
    u->status_due = true;
    return;
  }
  u->erase_active = true;
}

void foot_fw_data(foot_fw_update *u, uint32_t offset, const uint8_t *data, uint8_t length) {
  if (u->state != SF_FW_STATE_RECEIVING) {
    u->error = SF_FW_ERROR_NOT_STARTED;
    return;
  }
  /* Out-of-order or repeated chunks are refused without changing state: the status reply
   * carries NextOffset, so the host resends from there. */
  if (offset < u->next_offset) {
    u->error = SF_FW_ERROR_REPEATED;
    return;
  }
  if (offset != u->next_offset || length == 0u || length > FOOT_FW_CHUNK_MAX) {
    u->error = SF_FW_ERROR_BAD_OFFSET;
    return;
  }
  if (offset + length > u->image_size) return fail(u, SF_FW_ERROR_TOO_LARGE);
  bool last = offset + length == u->image_size;
  if (!last && length % 8u != 0u) { /* the next chunk would not be double-word aligned */
    u->error = SF_FW_ERROR_BAD_OFFSET;
    return;
  }
  if (foot_hal_flash_program(FOOT_FW_STAGING_ADDR + offset, data, length) != FOOT_HAL_OK) {
    return fail(u, SF_FW_ERROR_FLASH);
  }
  u->error = SF_FW_ERROR_NONE;
  u->next_offset += length;
}

void foot_fw_commit(foot_fw_update *u) {
  if (u->state != SF_FW_STATE_RECEIVING) {
    u->error = SF_FW_ERROR_NOT_STARTED;
    return;
  }
  if (u->next_offset != u->image_size) {
    u->error = SF_FW_ERROR_BAD_OFFSET;
    return;
  }
  u->verifying = true;
  u->verify_offset = 0;
  u->crc_state = FOOT_CRC32_INIT;
  u->image_state = FOOT_CRC32_INIT;
}

void foot_fw_abort(foot_fw_update *u) {
  restart(u);
  u->state = SF_FW_STATE_ABORTED;
}

void foot_fw_install(foot_fw_update *u) {
  if (u->state != SF_FW_STATE_VERIFIED) {
    u->error = SF_FW_ERROR_NOT_STARTED;
    return;
  }
  u->state = SF_FW_STATE_INSTALLING; /* page 0 first: a cut erase leaves no session behind */
  u->erase_base = FOOT_JOURNAL_ADDR;
  u->erase_bytes = FOOT_JOURNAL_PAGES * FOOT_FLASH_PAGE_BYTES;
  u->erase_offset = 0;
}

foot_hal_status foot_fw_confirm(foot_fw_update *u) {
  if (u->phase != FOOT_PHASE_TRIAL) return FOOT_HAL_OK; /* nothing to confirm */
  foot_journal j;
  foot_journal_scan(&j);
  foot_hal_status st = foot_journal_append(&j, FOOT_JREC_CONFIRM, 0, 0);
  if (st == FOOT_HAL_OK) u->phase = FOOT_PHASE_CONFIRMED;
  return st;
}

/* The staged, CRC-checked image as the bootloader will see it, and the downgrade policy. */
static foot_fw_error check_staged(const foot_fw_update *u) {
  uint8_t head[FOOT_IMAGE_DESC_OFFSET + FOOT_IMAGE_DESC_BYTES];
  if (u->image_size < sizeof head) return SF_FW_ERROR_NOT_APPLICATION;
  foot_hal_flash_read(FOOT_FW_STAGING_ADDR, head, sizeof head);
  foot_image_desc d;
  uint32_t sp, reset;
  foot_image_parse(head, &d, &sp, &reset);
  switch (foot_image_check_header(&d, sp, reset, u->image_size, FOOT_APP_ADDR)) {
    case FOOT_IMAGE_OK: break;
    case FOOT_IMAGE_WRONG_BOARD: return SF_FW_ERROR_WRONG_BOARD;
    case FOOT_IMAGE_TRUNCATED: return SF_FW_ERROR_TRUNCATED;
    default: return SF_FW_ERROR_NOT_APPLICATION;
  }
  if (d.image_size != u->image_size) return SF_FW_ERROR_NOT_APPLICATION; /* bytes behind it */
  if (foot_crc32_final(u->image_state) != d.image_crc32) return SF_FW_ERROR_IMAGE_CRC;
  if (d.version < u->running_version && !u->allow_downgrade) return SF_FW_ERROR_DOWNGRADE;
  return SF_FW_ERROR_NONE;
}

void foot_fw_tick(foot_fw_update *u, bool flash_free) {
  if (u->state == SF_FW_STATE_ERASING) u->erase_ticks++;
  if (u->erase_active || u->state == SF_FW_STATE_ERASING || u->state == SF_FW_STATE_INSTALLING) {
    erase_step(u, flash_free);
  }
  if (!u->verifying || !flash_free) return; /* no bank-2 reads while a save erases */
  uint8_t buf[256];
  uint32_t end = u->verify_offset + FOOT_FW_VERIFY_BYTES_PER_TICK;
  if (end > u->image_size) end = u->image_size;
  while (u->verify_offset < end) {
    uint32_t n = end - u->verify_offset;
    if (n > sizeof buf) n = sizeof buf;
    foot_hal_flash_read(FOOT_FW_STAGING_ADDR + u->verify_offset, buf, n);
    u->crc_state = foot_crc32_update(u->crc_state, buf, n);
    u->image_state = foot_image_crc_update(u->image_state, u->verify_offset, buf, n);
    u->verify_offset += n;
  }
  if (u->verify_offset < u->image_size) return;
  u->verifying = false;
  u->status_due = true;
  if (foot_crc32_final(u->crc_state) != u->image_crc32) return fail(u, SF_FW_ERROR_CRC_MISMATCH);
  foot_fw_error e = check_staged(u);
  if (e != SF_FW_ERROR_NONE) return fail(u, e);
  u->state = SF_FW_STATE_VERIFIED;
  u->error = SF_FW_ERROR_NONE;
}
