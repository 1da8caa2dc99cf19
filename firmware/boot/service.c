#include "service.h"

#include <string.h>

#include "foot/app.h" /* FOOT_HEARTBEAT_PERIOD_MS, FOOT_MODE_IDLE: the application's cadence */
#include "foot/config.h"
#include "foot/fw_service.h"
#include "foot/hal.h"
#include "sf/protocol.h"

foot_hal_status foot_boot_service_init(foot_boot_service *s, uint32_t build_id) {
  memset(s, 0, sizeof *s);
  foot_config cfg;
  s->config_valid = foot_config_load_pair(&cfg, NULL) == FOOT_CONFIG_OK;
  s->node = cfg.node_id; /* the defaults' (LF) without a valid page, as the application */
  s->build_id = build_id;
  foot_fw_init_bootloader(&s->fw);
  return foot_hal_can_init(s->node);
}

/* Sends a packed frame; its E2E counter steps only when the frame is queued. */
static bool send(foot_boot_service *s, bool packed, const foot_can_frame *f, uint8_t *counter) {
  if (!packed) return false;
  if (foot_hal_can_send(f) != FOOT_HAL_OK) {
    s->tx_dropped++;
    return false;
  }
  *counter = (uint8_t)(*counter + 1u);
  return true;
}

static bool send_status(foot_boot_service *s) {
  foot_fw_status_msg m = foot_fw_service_status(&s->fw);
  foot_can_frame f;
  return send(s, foot_frames_pack_fw_status(s->node, s->status_counter, &m, &f), &f, &s->status_counter);
}

static void send_heartbeat(foot_boot_service *s) {
  foot_can_counters can;
  foot_hal_can_counters(&can);
  foot_heartbeat_msg m;
  memset(&m, 0, sizeof m); /* no sensors, no mode: nothing runs but this service */
  m.fw_major = FOOT_FW_VERSION_MAJOR;
  m.fw_minor = FOOT_FW_VERSION_MINOR;
  m.fw_patch = FOOT_FW_VERSION_PATCH;
  m.node_id = s->node;
  m.mode = FOOT_MODE_IDLE;
  m.uptime_ms = (uint32_t)(foot_hal_time_us() / 1000u);
  m.can_rx_lost = (uint16_t)(can.rx_overflow > 0xFFFFu ? 0xFFFFu : can.rx_overflow);
  uint32_t dropped = can.tx_dropped + s->tx_dropped;
  m.can_tx_dropped = (uint16_t)(dropped > 0xFFFFu ? 0xFFFFu : dropped);
  m.config_valid = s->config_valid;
  m.build_id = s->build_id;
  m.image_phase = SF_IMAGE_PHASE_BOOTLOADER;
  foot_can_frame f;
  (void)send(s, foot_frames_pack_heartbeat(s->node, s->heartbeat_counter, &m, &f), &f, &s->heartbeat_counter);
}

static void receive(foot_boot_service *s) {
  foot_can_frame f;
  for (int i = 0; i < 8 && foot_hal_can_receive(&f); ++i) { /* bounded, as the application */
    foot_rx_msg m;
    if (foot_frames_decode(&s->rx, s->node, &f, &m) != FOOT_RX_OK) continue;
    if (m.kind == FOOT_RX_FW_CONTROL || m.kind == FOOT_RX_FW_DATA) {
      if (foot_fw_service_handle(&s->fw, &m)) (void)send_status(s);
    } else if ((m.kind == FOOT_RX_COMMAND || m.kind == FOOT_RX_COMMAND_ALL) &&
               m.u.command.command == SF_COMMAND_REBOOT) {
      s->reboot_pending = true; /* the boot checks run again */
    }
  }
}

void foot_boot_service_tick(foot_boot_service *s, uint32_t elapsed_ticks) {
  if (s->reboot_pending) foot_hal_reboot(); /* the status went out last tick */
  receive(s);
  foot_fw_tick(&s->fw, true); /* the only flash user here */
  if (s->fw.status_due) {
    s->fw.status_due = false;
    if (foot_fw_service_status_done(&s->fw, send_status(s))) s->reboot_pending = true;
  }
  s->heartbeat_ms += elapsed_ticks;
  if (s->heartbeat_ms >= FOOT_HEARTBEAT_PERIOD_MS) {
    s->heartbeat_ms = 0;
    send_heartbeat(s);
  }
  foot_hal_watchdog_kick();
}
