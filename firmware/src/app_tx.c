/* Frames the foot sends: FootState, raw diagnostics, heartbeat, service replies. */
#include <string.h>

#include "app_private.h"
#include "foot/hal.h"

static uint16_t sat16(uint32_t v) { return v > 0xFFFFu ? 0xFFFFu : (uint16_t)v; }

void foot_app_send(foot_app *app, foot_tx_kind kind, const void *msg) {
  foot_can_frame f;
  uint8_t counter = app->tx_counter[kind];
  bool packed = false;
  switch (kind) {
    case FOOT_TX_STATE: packed = foot_frames_pack_state(app->node, counter, msg, &f); break;
    case FOOT_TX_RAW_IMU: packed = foot_frames_pack_raw_imu(app->node, counter, msg, &f); break;
    case FOOT_TX_RAW_ADC: packed = foot_frames_pack_raw_adc(app->node, counter, msg, &f); break;
    case FOOT_TX_HEARTBEAT: packed = foot_frames_pack_heartbeat(app->node, counter, msg, &f); break;
    case FOOT_TX_PARAM_REPLY: packed = foot_frames_pack_param_reply(app->node, counter, msg, &f); break;
    case FOOT_TX_FW_STATUS: packed = foot_frames_pack_fw_status(app->node, counter, msg, &f); break;
    case FOOT_TX_KIND_COUNT: break;
  }
  if (!packed) return;
  if (foot_hal_can_send(&f) == FOOT_HAL_OK) {
    app->tx_counter[kind] = (uint8_t)(counter + 1u); /* +1 per frame actually sent */
  } else {
    app->tx_failed++; /* Fault_Can follows from it (foot_app_update_can_fault) */
  }
}

static void quat_out(const foot_cf *cf, float q[4]) {
  q[0] = cf->q.w;
  q[1] = cf->q.x;
  q[2] = cf->q.y;
  q[3] = cf->q.z;
}

void foot_app_send_state(foot_app *app, uint64_t now_us) {
  foot_state_msg m;
  memset(&m, 0, sizeof m);
  m.sample_time_us = foot_app_host_time_us(app, app->sole_time_us);
  quat_out(&app->cf_sole, m.sole_q);
  quat_out(&app->cf_shank, m.shank_q);
  memcpy(m.force_n, app->wrench.force_n, sizeof m.force_n);
  memcpy(m.torque_nm, app->wrench.torque_nm, sizeof m.torque_nm);
  m.contact = (uint8_t)app->contact.state;
  m.contact_hint = (uint8_t)foot_contact_active_hint(&app->contact, now_us);
  bool sole_ok = foot_mpu9250_ok(&app->imu_sole), shank_ok = foot_mpu9250_ok(&app->imu_shank);
  m.orientation_valid = sole_ok && app->cf_sole.initialised;
  m.shank_valid = shank_ok && app->cf_shank.initialised;
  m.wrench_valid = app->wrench_valid;
  m.accel_accepted = app->cf_sole.accel_accepted;
  m.saturated_fxy = app->wrench_valid && app->wrench.saturated_fxy;
  m.saturated_fz = app->wrench_valid && app->wrench.saturated_fz;
  m.saturated_torque = app->wrench_valid && app->wrench.saturated_torque;
  m.fault_imu_sole = !sole_ok;
  m.fault_imu_shank = !shank_ok;
  m.fault_adc = !foot_ads131m06_ok(&app->adc);
  m.fault_config = app->cfg_status != FOOT_CONFIG_OK;
  m.fault_can = foot_app_can_fault(app);
  m.adc_samples = app->wrench_samples;
  foot_app_send(app, FOOT_TX_STATE, &m);
}

void foot_app_send_raw_imu(foot_app *app) {
  foot_raw_imu_msg m;
  m.sample_time_us = foot_app_host_time_us(app, app->sole_time_us);
  memcpy(m.sole_accel, app->sole.accel_raw, sizeof m.sole_accel);
  memcpy(m.shank_accel, app->shank.accel_raw, sizeof m.shank_accel);
  memcpy(m.sole_gyro, app->sole.gyro_raw, sizeof m.sole_gyro);
  memcpy(m.shank_gyro, app->shank.gyro_raw, sizeof m.shank_gyro);
  m.sole_temp_c = app->sole.temp_c;
  m.shank_temp_c = app->shank.temp_c;
  foot_app_send(app, FOOT_TX_RAW_IMU, &m);
}

void foot_app_send_raw_adc(foot_app *app) {
  foot_raw_adc_msg m;
  m.sample_time_us = foot_app_host_time_us(app, foot_hal_time_us());
  memcpy(m.bridge, app->adc_last.code, sizeof m.bridge);
  m.status = app->adc_last.status;
  foot_app_send(app, FOOT_TX_RAW_ADC, &m);
}

void foot_app_send_heartbeat(foot_app *app, uint64_t now_us) {
  foot_can_counters can;
  foot_hal_can_counters(&can);
  uint32_t lost = can.rx_overflow;
  for (int k = 0; k < FOOT_RX_KIND_COUNT; ++k) lost += app->rx.e2e[k].lost_frames;
  foot_heartbeat_msg m = {
      .fw_major = (uint8_t)(app->fw.running_version >> 16),
      .fw_minor = (uint8_t)(app->fw.running_version >> 8),
      .fw_patch = (uint8_t)app->fw.running_version,
      .node_id = app->node,
      .mode = (uint8_t)app->mode,
      .uptime_ms = (uint32_t)(now_us / 1000u),
      .tick_cycles_mean = app->cycles.last_mean,
      .tick_cycles_max = app->cycles.last_max,
      .imu_sole_faults = sat16(app->imu_sole.counters.faults),
      .imu_shank_faults = sat16(app->imu_shank.counters.faults),
      .adc_crc_errors = sat16(app->adc.counters.crc_errors),
      .adc_status_errors = sat16(app->adc.counters.status_errors),
      .can_rx_lost = sat16(lost),
      .can_tx_dropped = sat16(can.tx_dropped + app->tx_failed),
      .reinits = sat16(app->imu_sole.counters.reinits + app->imu_shank.counters.reinits + app->adc.counters.reinits),
      .reboots = app->reboots > 255u ? 255u : (uint8_t)app->reboots,
      .config_valid = app->cfg_status == FOOT_CONFIG_OK,
      .imu_sole_ok = foot_mpu9250_ok(&app->imu_sole),
      .imu_shank_ok = foot_mpu9250_ok(&app->imu_shank),
      .adc_ok = foot_ads131m06_ok(&app->adc),
      .state_rate_hz = app->state_rate_hz,
      .last_command = app->last_command,
      .last_command_status = app->last_command_status,
      .commands_refused = app->commands_refused > 255u ? 255u : (uint8_t)app->commands_refused,
      .config_page_b = app->cfg_page == FOOT_CONFIG_PAGE_B,
      .build_id = app->fw.running_build_id,
      .image_phase = (uint8_t)app->fw.phase,
  };
  foot_app_send(app, FOOT_TX_HEARTBEAT, &m);
}
