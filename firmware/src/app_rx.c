/* Frames the foot receives: time sync, contact hint, commands, parameters, update. */
#include <string.h>

#include "app_private.h"
#include "foot/fw_service.h"
#include "foot/hal.h"
#include "foot/params.h"
#include "sf/protocol.h" /* the command, parameter and update op codes (SF_COMMAND_*, ...) */

static bool valid_state_rate(uint16_t hz) { return hz == 400u || hz == 200u || hz == 100u || hz == 50u; }
static bool valid_raw_rate(uint16_t hz) { return hz == 0u || (hz <= 1000u && 1000u % hz == 0u); }

static void clear_faults(foot_app *app) {
  memset(&app->imu_sole.counters, 0, sizeof app->imu_sole.counters);
  memset(&app->imu_shank.counters, 0, sizeof app->imu_shank.counters);
  memset(&app->adc.counters, 0, sizeof app->adc.counters);
  for (int k = 0; k < FOOT_RX_KIND_COUNT; ++k) app->rx.e2e[k].lost_frames = 0;
  app->rx_rejected = 0;
  app->tx_failed = 0;
  app->tx_failed_seen = 0;
  app->can_fault_hold_ms = 0;
}

static foot_command_status command(foot_app *app, uint8_t cmd, uint8_t mode, uint16_t state_hz, uint16_t raw_hz,
                                   uint64_t now_us) {
  switch (cmd) {
    case SF_COMMAND_SET_MODE:
      if (!valid_state_rate(state_hz) || !valid_raw_rate(raw_hz)) {
        app->rx_rejected++; /* keep the current mode rather than half-apply */
        return FOOT_CMD_BAD_ARGUMENT;
      }
      app->mode = (foot_mode)mode;
      app->state_rate_hz = state_hz;
      app->raw_rate_hz = raw_hz;
      app->state_phase = app->raw_phase = app->adc_raw_phase = 0;
      return FOOT_CMD_OK;
    case SF_COMMAND_TARE:
      if (foot_app_loaded(app, now_us)) return FOOT_CMD_REFUSED_LOADED;
      foot_ft_start_tare(&app->ft);
      return FOOT_CMD_OK;
    case SF_COMMAND_REBOOT: app->reboot_pending = true; return FOOT_CMD_OK;
    case SF_COMMAND_CLEAR_FAULTS: clear_faults(app); return FOOT_CMD_OK;
    default: return FOOT_CMD_OK; /* nop */
  }
}

/* The outcome goes into the Heartbeat (LastCommand, LastCommandStatus, CommandsRefused). */
static void record_command(foot_app *app, uint8_t cmd, foot_command_status st) {
  app->last_command = cmd;
  app->last_command_status = (uint8_t)st;
  if (st != FOOT_CMD_OK) app->commands_refused++;
}

static void param_request(foot_app *app, uint8_t op, uint16_t id, float value, uint64_t now_us) {
  foot_param_targets t = {
      &app->cfg, &app->cf_params, &app->contact, &app->ft, foot_app_loaded(app, now_us), foot_app_flash_busy(app),
      &app->save};
  foot_param_reply_msg reply = {op, id, 0.0f, FOOT_PARAM_OK};
  foot_param_status st = FOOT_PARAM_OK;
  if (op == SF_PARAM_OP_SET) {
    st = foot_param_set(&t, id, value);
  } else if (op == SF_PARAM_OP_SAVE) {
    st = foot_param_save(&t);
    if (st == FOOT_PARAM_OK) {
      app->save_param_id = id; /* answered when the page is written (foot_app_save_tick) */
      return;
    }
  }
  float now_value = 0.0f;
  foot_param_status get = foot_param_get(&t, id, &now_value);
  if (st == FOOT_PARAM_OK && op != SF_PARAM_OP_SAVE) st = get;
  reply.value = get == FOOT_PARAM_OK ? now_value : value;
  reply.status = (uint8_t)st;
  foot_app_send(app, FOOT_TX_PARAM_REPLY, &reply);
}

static void fw_reply(foot_app *app) {
  foot_fw_status_msg m = foot_fw_service_status(&app->fw);
  foot_app_send(app, FOOT_TX_FW_STATUS, &m);
}

static void handle(foot_app *app, const foot_rx_msg *m, uint64_t now_us) {
  switch (m->kind) {
    case FOOT_RX_TIME_SYNC:
      /* Polled at the start of the tick: the frame arrived at most one tick earlier. */
      /* Modulo 2^64 (any host time is valid, signed arithmetic would overflow near 2^63). */
      app->host_offset_us = (int64_t)(m->u.host_time_us + FOOT_TIME_SYNC_WIRE_US - now_us);
      return;
    case FOOT_RX_CONTACT_HINT: foot_contact_set_hint(&app->contact, (foot_contact_hint)m->u.hint, now_us); return;
    case FOOT_RX_COMMAND:
    case FOOT_RX_COMMAND_ALL:
      record_command(app, m->u.command.command,
                     command(app, m->u.command.command, m->u.command.mode, m->u.command.state_rate_hz,
                             m->u.command.raw_rate_hz, now_us));
      return;
    case FOOT_RX_PARAM_REQUEST:
      param_request(app, m->u.param.op, m->u.param.param_id, m->u.param.value, now_us);
      return;
    case FOOT_RX_FW_CONTROL:
    case FOOT_RX_FW_DATA:
      /* Shared with the bootloader (foot/fw_service.h); a data chunk's acknowledgement goes
       * out once per tick, after the tick's FootState (app.c). */
      if (foot_fw_service_handle(&app->fw, m)) fw_reply(app);
      return;
    case FOOT_RX_KIND_COUNT: return;
  }
}

void foot_app_process_rx(foot_app *app, uint64_t now_us) {
  foot_can_frame f;
  /* Bounded: a flooded bus cannot starve the sensors (RX FIFO0 holds three frames). */
  for (int i = 0; i < 8 && foot_hal_can_receive(&f); ++i) {
    foot_rx_msg m;
    foot_rx_status st = foot_frames_decode(&app->rx, app->node, &f, &m);
    if (st == FOOT_RX_OK) {
      handle(app, &m, now_us);
    } else if (st != FOOT_RX_NOT_MINE) {
      /* A corrupted, malformed, repeated or out-of-sequence frame is counted and dropped: it
       * says nothing about this foot's own health, and latching a fault on it would take a
       * healthy foot away from the controller for good. The E2E counter gap it leaves shows
       * up in the heartbeat's CanRxLost. */
      app->rx_rejected++;
    }
  }
}
