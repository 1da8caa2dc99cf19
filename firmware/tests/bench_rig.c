#include "bench_rig.h"

#include "sf/e2e.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

#include "foot/config.h"
#include "foot_native.h"
#include "test_helpers.h"

rig R;

static void tick_hook(void *ctx, uint64_t time_us) {
  (void)ctx;
  (void)time_us;
  mpu_model_sample(&R.sole);
  mpu_model_sample(&R.shank);
  ads_model_tick(&R.adc);
}

void rig_boot(uint8_t node) {
  foot_native_reset();
  memset(&R, 0, sizeof R);
  mpu_model_init(&R.sole, 0x71u, 1u);
  mpu_model_init(&R.shank, 0x71u, 2u);
  ads_model_init(&R.adc, 3u);
  mpu_model_attach(&R.sole, FOOT_SPI_IMU_SOLE);
  mpu_model_attach(&R.shank, FOOT_SPI_IMU_SHANK);
  ads_model_attach(&R.adc);
  foot_native_set_tick_hook(tick_hook, NULL);
  if (node != 0u) {
    foot_config cfg;
    foot_config_defaults(&cfg);
    cfg.node_id = node;
    assert_int_equal(foot_config_save_pair(&cfg, NULL), FOOT_HAL_OK);
  }
  foot_app_init(&R.app);
}

void rig_restart(void) { foot_app_init(&R.app); }

static void drain_tx(void) {
  foot_can_frame f;
  while (foot_native_can_pop_tx(&f)) {
    const sf_msg_info_t *info;
    double values[SF_MSG_MAX_SIGNALS];
    sf_frame_status_t st = sf_frame_decode(&R.host_rx, f.id, f.data, f.len, &info, values, NULL);
    if (st != SF_FRAME_OK) {
      R.host_errors++;
      continue;
    }
    R.frames_seen[f.id]++;
    memcpy(R.last[f.id], values, sizeof values);
  }
}

void rig_run(uint32_t ticks) {
  for (uint32_t i = 0; i < ticks; ++i) {
    uint32_t elapsed = foot_hal_wait_tick();
    if (R.tick != NULL) {
      R.tick(elapsed);
    } else {
      foot_app_tick(&R.app, elapsed);
    }
    drain_tx();
  }
}

static int signal_index(uint32_t id, const char *name) {
  const sf_msg_info_t *info = sf_msg_find(id);
  if (info == NULL) fail_msg("0x%03X is not in the DBC", (unsigned)id);
  for (int i = 0; i < info->signal_count; ++i) {
    if (strcmp(info->signals[i].name, name) == 0) return i;
  }
  fail_msg("0x%03X has no signal %s", (unsigned)id, name);
  return -1;
}

double rig_value(uint32_t id, const char *name) {
  if (R.frames_seen[id] == 0u) fail_msg("no frame 0x%03X was received", (unsigned)id);
  return R.last[id][signal_index(id, name)];
}

bool rig_send(uint32_t id, const char *const *names, const double *values, unsigned count) {
  double v[SF_MSG_MAX_SIGNALS] = {0};
  for (unsigned i = 0; i < count; ++i) v[signal_index(id, names[i])] = values[i];
  foot_can_frame f = {id, 0, {0}};
  int len = sf_frame_encode(id, v, R.host_counter[id]++, f.data, sizeof f.data);
  assert_true(len > 0);
  f.len = (uint8_t)len;
  return foot_native_can_push_rx(&f);
}

bool rig_send_chunk(uint32_t id, uint32_t offset, const uint8_t *data, uint8_t len) {
  const char *names[] = {"Offset", "Length"};
  const double v[] = {offset, len};
  double all[SF_MSG_MAX_SIGNALS] = {0};
  for (unsigned i = 0; i < 2; ++i) all[signal_index(id, names[i])] = v[i];
  foot_can_frame f = {id, 0, {0}};
  uint8_t counter = R.host_counter[id]++;
  int n = sf_frame_encode(id, all, counter, f.data, sizeof f.data);
  assert_true(n == 64 && len <= 48);
  memcpy(f.data + 8, data, len); /* Data0..5: the image bytes as they are, little-endian */
  sf_e2e_protect(id, f.data, (size_t)n, counter);
  f.len = (uint8_t)n;
  return foot_native_can_push_rx(&f);
}

void rig_set_wrench(double fx, double fy, double fz, double mx, double my, double mz) {
  const double w[6] = {fx, fy, fz, mx, my, mz}, diag[6] = {800, 800, 2000, 20, 20, 20};
  for (int i = 0; i < 6; ++i) R.adc.base_code[i] = (int32_t)lround(w[i] / diag[i] * 8388608.0);
}

double rig_param(uint32_t request_id, uint8_t op, uint16_t id, double value, double *status) {
  const char *names[] = {"Op", "ParamId", "Value"};
  const double v[] = {op, id, value};
  uint32_t reply_id = request_id + 0x010u; /* ParamReply: the next message type, same node */
  assert_true(rig_send(request_id, names, v, 3));
  R.frames_seen[reply_id] = 0;
  for (int i = 0; i < 100 && R.frames_seen[reply_id] == 0u; ++i) rig_run(1); /* a save: ~25 ticks */
  assert_int_equal(R.frames_seen[reply_id], 1);
  assert_near(rig_value(reply_id, "ParamId"), id, 0);
  *status = rig_value(reply_id, "Status");
  return rig_value(reply_id, "Value");
}
