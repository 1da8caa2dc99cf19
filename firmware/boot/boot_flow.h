/* What the bootloader does at every reset, before it jumps (firmware/boot/README.md):
 * finishes an install or a revert the journal says is under way (page swap of the slot and
 * the staging area through the scratch page, every step journalled), counts the boots of a
 * new image that has not confirmed itself and swaps the previous one back after
 * FOOT_BOOT_MAX_TRIALS of them, and checks the slot's image descriptor: the result says
 * whether to jump into the application or to stay in the bootloader (serving updates on
 * the bus). Portable: it only uses the HAL's flash calls, so the native tests run it. */
#ifndef FOOT_BOOT_FLOW_H
#define FOOT_BOOT_FLOW_H

#include <stdbool.h>

#include "foot/boot_journal.h"
#include "foot/image.h"

typedef struct {
  bool jump;                  /* the slot holds a verified image: start it */
  foot_boot_phase phase;      /* journal phase after this boot's work */
  foot_image_status slot;     /* the slot image's check */
  foot_image_desc desc;       /* its descriptor (valid when slot == FOOT_IMAGE_OK) */
  uint32_t initial_sp, entry; /* its first two vectors */
  uint16_t steps_run;         /* swap steps this boot performed */
  foot_hal_status flash;      /* FOOT_HAL_OK, or the flash error that stopped the work */
} foot_boot_result;

/* Called with the watchdog running; kick() is called between flash operations. */
void foot_boot_run(foot_boot_result *r, void (*kick)(void));

#endif
