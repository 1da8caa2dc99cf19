/* The bootloader on the bus (firmware/boot/README.md "On the bus"): when the slot holds no
 * image it may start (none, a corrupt one, or a new one that failed its trial boots with no
 * way back), the foot still answers on the CAN FD bus with its node's IDs: a Heartbeat every
 * 100 ms (ImagePhase bootloader; the bootloader's version and build ID), FootCommand reboot,
 * and the FwUpdate* frames into the staging slot with the application's own code
 * (foot/fw_update.h, foot/fw_service.h): begin, chunks, NextOffset, commit (CRC-32 and the
 * image descriptor), install. The install journals the request and reboots: the swap and the
 * jump into the new image follow as after any install. Portable (HAL calls only). */
#ifndef FOOT_BOOT_SERVICE_H
#define FOOT_BOOT_SERVICE_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/frames.h"
#include "foot/fw_update.h"

typedef struct {
  uint8_t node; /* from the config page (defaults: LF) */
  bool config_valid;
  uint32_t build_id; /* of the bootloader itself */
  foot_fw_update fw;
  foot_frames_rx rx;
  uint8_t heartbeat_counter, status_counter; /* E2E counters of the frames sent */
  uint32_t heartbeat_ms;
  uint32_t tx_dropped;
  bool reboot_pending; /* reboot on the next tick (the last frame is out) */
} foot_boot_service;

/* Config, CAN FD on the node's filters, the transfer. Not FOOT_HAL_OK: no bus to serve. The
 * board (foot_hal_init) must be up. */
foot_hal_status foot_boot_service_init(foot_boot_service *s, uint32_t build_id);
/* One 1 ms tick: received frames, the transfer's background work, its status, the heartbeat. */
void foot_boot_service_tick(foot_boot_service *s, uint32_t elapsed_ticks);

#endif
