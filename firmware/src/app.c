#include "app_private.h"

#include <string.h>

#include "foot/fw_service.h"
#include "foot/hal.h"
#include "foot/params.h"
#include "foot/reset_count.h"

void foot_app_init(foot_app *app) {
  memset(app, 0, sizeof *app);
  app->reboots = foot_reset_count_boot();
  foot_hal_watchdog_start(FOOT_WATCHDOG_MS);
  app->cfg_status = foot_config_load_pair(&app->cfg, &app->cfg_page);
  app->node = app->cfg.node_id;
  foot_mpu9250_init(&app->imu_sole, FOOT_SPI_IMU_SOLE);
  foot_mpu9250_init(&app->imu_shank, FOOT_SPI_IMU_SHANK);
  foot_ads131m06_init(&app->adc, FOOT_SPI_ADC, FOOT_PIN_ADC_DRDY, FOOT_PIN_ADC_SYNC_RESET);
  foot_cf_params_default(&app->cf_params);
  foot_cf_reset(&app->cf_sole);
  foot_cf_reset(&app->cf_shank);
  foot_ft_init(&app->ft, &app->cfg);
  foot_contact_init(&app->contact, app->cfg.contact_on_n, app->cfg.contact_off_n);
  foot_fw_init(&app->fw);
  /* Streams from power-up so a foot is useful without any command. */
  app->mode = FOOT_MODE_STREAM;
  app->state_rate_hz = 400;
  app->raw_rate_hz = 0;
  if (foot_hal_can_init(app->node) != FOOT_HAL_OK) app->can_init_failed = true;
}

bool foot_app_loaded(const foot_app *app, uint64_t now_us) {
  return app->contact.state == FOOT_CONTACT_STANCE ||
         foot_contact_active_hint(&app->contact, now_us) == FOOT_HINT_STANCE;
}

bool foot_app_flash_busy(const foot_app *app) {
  return app->save.active || app->fw.erase_active || app->fw.state == SF_FW_STATE_ERASING ||
         app->fw.state == SF_FW_STATE_INSTALLING || app->fw.verifying;
}

/* A new image on trial confirms itself once it has run FOOT_FW_CONFIRM_HEALTHY_MS with its
 * sensors and its config in order (the host may confirm it earlier). */
void foot_app_confirm_when_healthy(foot_app *app, uint64_t now_us) {
  if (app->fw.phase != FOOT_PHASE_TRIAL || now_us < FOOT_FW_CONFIRM_HEALTHY_MS * 1000ull) return;
  if (foot_app_flash_busy(app) || !foot_mpu9250_ok(&app->imu_sole) || !foot_mpu9250_ok(&app->imu_shank) ||
      !foot_ads131m06_ok(&app->adc)) {
    return;
  }
  (void)foot_fw_confirm(&app->fw);
}

void foot_app_save_tick(foot_app *app) {
  if (!app->save.active) return;
  foot_hal_status hs = foot_config_save_step(&app->save, &app->cfg_page);
  if (hs == FOOT_HAL_BUSY) return;
  if (hs == FOOT_HAL_OK) app->cfg_status = FOOT_CONFIG_OK; /* the page is valid now */
  foot_param_targets t = {&app->cfg, &app->cf_params, &app->contact, &app->ft, false, false, &app->save};
  foot_param_reply_msg reply = {2u, app->save_param_id, 0.0f,
                                (uint8_t)(hs == FOOT_HAL_OK ? FOOT_PARAM_OK : FOOT_PARAM_FLASH_ERROR)};
  (void)foot_param_get(&t, app->save_param_id, &reply.value); /* the echo; 0 for an unknown ID */
  foot_app_send(app, FOOT_TX_PARAM_REPLY, &reply);
}

uint32_t foot_app_host_time_us(const foot_app *app, uint64_t local_us) {
  return (uint32_t)(local_us + (uint64_t)app->host_offset_us); /* modulo 2^64, then 2^32 */
}

/* dt between two accepted samples; a gap after a fault is capped so the first sample
 * after recovery does not integrate a long stale interval. */
static float sample_dt_s(uint64_t *last_us, uint64_t now_us) {
  uint64_t prev = *last_us;
  *last_us = now_us;
  if (prev == 0u || now_us <= prev) return 0.001f;
  uint64_t dt = now_us - prev;
  if (dt > 10000u) dt = 1000u;
  return (float)dt * 1e-6f;
}

/* One IMU's filter step; with poll, a port that services SPI by CPU gets a look between
 * its two halves so a background burst keeps shifting (with DMA that is a no-op). */
static void filter_step(foot_cf *cf, const foot_cf_params *p, bool stance, const foot_imu_sample *s, uint64_t *last_us,
                        uint64_t now_us, bool poll) {
  float dt = sample_dt_s(last_us, now_us);
  bool initialised = foot_cf_propagate(cf, p, stance, s->gyro_radps, s->accel_g, dt);
  if (poll) foot_hal_spi_poll();
  if (initialised) foot_cf_correct(cf, p, stance, s->accel_g);
}

static void read_adc(foot_app *app) {
  const foot_adc_sample *s = &app->adc_last; /* written only when the driver returns true */
  if (!foot_ads131m06_end(&app->adc, &app->adc_last)) return;
  for (uint32_t ch = 0; ch < ADS131M06_CHANNELS; ++ch) app->adc_sum[ch] += s->norm[ch];
  if (app->adc_count < 255u) app->adc_count++;
}

/* Both IMUs and the ADC frame. The sole is read first; the shank's burst then shifts in
 * the background (moved by DMA on the MCU) while the sole's filter runs and the ADC frame
 * is completed and summed, so that CPU work overlaps the burst's 1.9 k cycles of SPI time
 * instead of adding to it. */
static void read_sensors(foot_app *app, uint64_t now_us, bool slow_allowed) {
  bool stance = app->contact.state == FOOT_CONTACT_STANCE;
  /* The drivers write the sample only when they return true: decoded in place, no copy. */
  bool sole_fresh = foot_mpu9250_begin(&app->imu_sole, slow_allowed) && foot_mpu9250_end(&app->imu_sole, &app->sole);
  /* At most one slow-clock register read per tick. */
  slow_allowed = slow_allowed && !app->imu_sole.used_slow;
  bool shank_started = foot_mpu9250_begin(&app->imu_shank, slow_allowed);
  if (sole_fresh) {
    filter_step(&app->cf_sole, &app->cf_params, stance, &app->sole, &app->sole_time_us, now_us, shank_started);
  } else if (!foot_mpu9250_ok(&app->imu_sole)) {
    foot_cf_reset(&app->cf_sole); /* re-initialise from gravity once the IMU is back */
  }
  read_adc(app);
  if (shank_started && foot_mpu9250_end(&app->imu_shank, &app->shank)) {
    filter_step(&app->cf_shank, &app->cf_params, stance, &app->shank, &app->shank_time_us, now_us, false);
  } else if (!foot_mpu9250_ok(&app->imu_shank)) {
    foot_cf_reset(&app->cf_shank);
  }
}

/* 400 Hz: boxcar mean of the conversions since the last update -> wrench -> contact. */
static void update_wrench(foot_app *app, uint64_t now_us) {
  bool valid = foot_ads131m06_ok(&app->adc) && app->adc_count > 0u;
  if (valid) {
    float mean[ADS131M06_CHANNELS];
    for (uint32_t ch = 0; ch < ADS131M06_CHANNELS; ++ch) {
      mean[ch] = app->adc_sum[ch] / (float)app->adc_count;
      app->adc_sum[ch] = 0.0f;
    }
    foot_ft_update(&app->ft, mean, app->contact.state == FOOT_CONTACT_SWING, &app->wrench);
  }
  app->wrench_samples = app->adc_count;
  app->adc_count = 0;
  app->wrench_valid = valid && !foot_ft_tare_running(&app->ft);
  foot_contact_update(&app->contact, app->wrench.force_n[2], app->wrench_valid, now_us);
}

/* Fires on the ticks where floor(rate * k / 1000) increments: the mean period is exact and
 * the jitter is at most one tick. */
static bool rate_due(uint32_t *phase, uint32_t rate_hz) {
  if (rate_hz == 0u) return false;
  *phase += rate_hz;
  if (*phase < 1000u) return false;
  *phase -= 1000u;
  return true;
}

void foot_app_update_can_fault(foot_app *app, uint32_t elapsed_ms) {
  if (app->tx_failed != app->tx_failed_seen) {
    app->tx_failed_seen = app->tx_failed;
    app->can_fault_hold_ms = FOOT_CAN_FAULT_HOLD_MS;
  } else {
    app->can_fault_hold_ms = app->can_fault_hold_ms > elapsed_ms ? app->can_fault_hold_ms - elapsed_ms : 0u;
  }
}

static void record_cycles(foot_cycle_stats *c, uint32_t cycles) {
  c->sum += cycles;
  if (cycles > c->max) c->max = cycles;
  if (++c->tick_count < FOOT_CYCLE_WINDOW_TICKS) return;
  uint64_t mean = c->sum / c->tick_count;
  c->last_mean = mean > 0xFFFFu ? 0xFFFFu : (uint16_t)mean;
  c->last_max = c->max > 0xFFFFu ? 0xFFFFu : (uint16_t)c->max;
  c->sum = 0;
  c->max = 0;
  c->tick_count = 0;
}

void foot_app_tick(foot_app *app, uint32_t elapsed_ticks) {
  uint32_t start = foot_hal_cycles(), slept_at_start = foot_hal_sleep_cycles();
  if (app->reboot_pending) foot_hal_reboot(); /* the reply went out last tick */
  uint64_t now = foot_hal_time_us();
  app->tick_count++;
  if (++app->led_phase_ms >= 1000u) app->led_phase_ms = 0;
  if (elapsed_ticks > 1u) app->overruns += elapsed_ticks - 1u;

  foot_app_process_rx(app, now);
  /* What this tick will send decides whether it may also carry a slow IMU register read:
   * the busy ticks (FootState, Heartbeat) never do. */
  bool state_due = app->mode != FOOT_MODE_IDLE && rate_due(&app->state_phase, app->state_rate_hz);
  if (app->heartbeat_ms < FOOT_HEARTBEAT_PERIOD_MS) app->heartbeat_ms++;
  bool heartbeat_due = app->heartbeat_ms >= FOOT_HEARTBEAT_PERIOD_MS && !state_due;
  foot_ads131m06_begin(&app->adc); /* the ADC frame shifts on SPI2 while SPI1 reads the IMUs */
  read_sensors(app, now, !state_due && !heartbeat_due);
  if (rate_due(&app->force_phase, FOOT_FORCE_RATE_HZ)) update_wrench(app, now);
  if (state_due) foot_app_send_state(app, now);
  if (app->mode == FOOT_MODE_STREAM_RAW) {
    if (rate_due(&app->raw_phase, app->raw_rate_hz)) foot_app_send_raw_imu(app);
    uint32_t adc_rate = app->raw_rate_hz < FOOT_FORCE_RATE_HZ ? app->raw_rate_hz : FOOT_FORCE_RATE_HZ;
    if (rate_due(&app->adc_raw_phase, adc_rate)) foot_app_send_raw_adc(app);
  }
  /* A due heartbeat waits for a tick without a FootState (at most one tick), which keeps
   * the two heaviest frames off the same tick. */
  if (heartbeat_due) {
    app->heartbeat_ms = 0;
    foot_app_send_heartbeat(app, now);
  }
  foot_app_update_can_fault(app, elapsed_ticks);
  foot_fw_tick(&app->fw, !app->save.active); /* one erase at a time: a save first */
  foot_app_save_tick(app);
  if (app->fw.status_due) {
    app->fw.status_due = false;
    foot_fw_status_msg m = foot_fw_service_status(&app->fw);
    uint8_t counter = app->tx_counter[FOOT_TX_FW_STATUS];
    foot_app_send(app, FOOT_TX_FW_STATUS, &m);
    /* Into the bootloader on the next tick, once the host has been told. */
    if (foot_fw_service_status_done(&app->fw, app->tx_counter[FOOT_TX_FW_STATUS] != counter)) {
      app->reboot_pending = true;
    }
  }
  foot_app_confirm_when_healthy(app, now);
  foot_hal_gpio_write(FOOT_PIN_LED, app->led_phase_ms < 500u); /* 1 Hz blink, 50 % duty */
  foot_hal_watchdog_kick();
  /* CPU load: the tick's cycles minus those asleep waiting for SPI DMA. */
  uint32_t slept = foot_hal_sleep_cycles() - slept_at_start;
  record_cycles(&app->cycles, foot_hal_cycles() - start - slept);
}
