#include "boot_flow.h"

#include <string.h>

static void (*kick_fn)(void);

static void kick(void) {
  if (kick_fn != NULL) kick_fn();
}

/* dst page := src page (erase, then program 256 bytes at a time). */
static foot_hal_status copy_page(uint32_t dst, uint32_t src) {
  foot_hal_status st = foot_hal_flash_erase_page(dst);
  kick();
  uint8_t buf[256];
  for (uint32_t off = 0; st == FOOT_HAL_OK && off < FOOT_FLASH_PAGE_BYTES; off += sizeof buf) {
    foot_hal_flash_read(src + off, buf, sizeof buf);
    bool blank = true;
    for (uint32_t i = 0; i < sizeof buf && blank; ++i) blank = buf[i] == 0xFFu;
    if (!blank) st = foot_hal_flash_program(dst + off, buf, sizeof buf);
  }
  kick();
  return st;
}

/* Step s of a swap: page s / 3 goes slot -> scratch, staging -> slot, scratch -> staging.
 * Each step only reads what the steps before it left intact, so it can be redone. */
static foot_hal_status swap_step(uint16_t s) {
  uint32_t page = s / FOOT_SWAP_STEPS_PER_PAGE;
  uint32_t slot = FOOT_APP_ADDR + page * FOOT_FLASH_PAGE_BYTES;
  uint32_t staging = FOOT_STAGING_ADDR + page * FOOT_FLASH_PAGE_BYTES;
  switch (s % FOOT_SWAP_STEPS_PER_PAGE) {
    case 0: return copy_page(FOOT_SCRATCH_ADDR, slot);
    case 1: return copy_page(slot, staging);
    default: return copy_page(staging, FOOT_SCRATCH_ADDR);
  }
}

static foot_hal_status run_swap(foot_journal *j, uint8_t pass, foot_boot_result *r) {
  uint16_t steps = (uint16_t)(j->pages * FOOT_SWAP_STEPS_PER_PAGE);
  for (uint16_t s = j->steps_done[pass]; s < steps; ++s) {
    foot_hal_status st = swap_step(s);
    if (st == FOOT_HAL_OK) st = foot_journal_append(j, FOOT_JREC_STEP, pass, s);
    if (st != FOOT_HAL_OK) return st;
    r->steps_run++;
  }
  return foot_journal_append(j, FOOT_JREC_SWAP_DONE, pass, 0);
}

static foot_image_status check_slot(foot_boot_result *r) {
  r->slot = foot_image_check(FOOT_APP_ADDR, FOOT_APP_SLOT_BYTES, FOOT_APP_ADDR, &r->desc);
  uint32_t v[2];
  foot_hal_flash_read(FOOT_APP_ADDR, v, sizeof v);
  r->initial_sp = v[0];
  r->entry = v[1];
  return r->slot;
}

/* The previous image, in the staging area since the install, is worth swapping back. */
static bool previous_valid(void) {
  foot_image_desc d;
  return foot_image_check(FOOT_STAGING_ADDR, FOOT_APP_SLOT_BYTES, FOOT_APP_ADDR, &d) == FOOT_IMAGE_OK;
}

void foot_boot_run(foot_boot_result *r, void (*kick_cb)(void)) {
  memset(r, 0, sizeof *r);
  kick_fn = kick_cb;
  foot_journal j;
  foot_journal_scan(&j);
  for (;;) {
    r->phase = foot_journal_phase(&j);
    switch (r->phase) {
      case FOOT_PHASE_INSTALLING: r->flash = run_swap(&j, 0, r); break;
      case FOOT_PHASE_REVERTING: r->flash = run_swap(&j, 1, r); break;
      case FOOT_PHASE_TRIAL: {
        bool slot_ok = check_slot(r) == FOOT_IMAGE_OK;
        if ((!slot_ok || j.trials >= FOOT_BOOT_MAX_TRIALS) && previous_valid()) {
          r->flash = run_swap(&j, 1, r); /* give the previous image back */
          break;
        }
        /* Nothing valid to run, or a new image that keeps failing with no way back: stay in
         * the bootloader, which answers on the bus and takes another image (main.c). */
        if (!slot_ok || j.trials >= FOOT_BOOT_MAX_TRIALS) return;
        r->flash = foot_journal_append(&j, FOOT_JREC_TRIAL, 0, 0);
        r->jump = r->flash == FOOT_HAL_OK;
        return;
      }
      default: /* idle, confirmed, reverted: the slot's image, if it checks out */
        r->jump = check_slot(r) == FOOT_IMAGE_OK;
        return;
    }
    if (r->flash != FOOT_HAL_OK) return;
  }
}
