#include "foot/ft_sensor.h"

#include <math.h>
#include <string.h>

void foot_ft_init(foot_ft *ft, const foot_config *cfg) {
  memset(ft, 0, sizeof *ft);
  memcpy(ft->cal, cfg->cal, sizeof ft->cal);
  memcpy(ft->bridge_offset, cfg->bridge_offset, sizeof ft->bridge_offset);
  ft->rezero_limit_n = FOOT_FT_REZERO_LIMIT_DEFAULT_N;
}

/* C (x - x0), before the zero offset. */
static void calibrated(const foot_ft *ft, const float bridge[6], float w[6]) {
  float d[6];
  for (int j = 0; j < 6; ++j) d[j] = bridge[j] - ft->bridge_offset[j];
  for (int i = 0; i < 6; ++i) {
    float s = 0.0f;
    for (int j = 0; j < 6; ++j) s += ft->cal[i * 6 + j] * d[j];
    w[i] = s;
  }
}

static void wrench_from(const foot_ft *ft, const float bridge[6], const float w[6], foot_wrench *out) {
  for (int i = 0; i < 3; ++i) {
    out->force_n[i] = w[i] - ft->zero[i];
    out->torque_nm[i] = w[3 + i] - ft->zero[3 + i];
  }
  bool clipped = false;
  for (int j = 0; j < 6; ++j) clipped = clipped || fabsf(bridge[j]) >= FOOT_FT_BRIDGE_CLIP;
  out->saturated_fxy =
      clipped || fabsf(out->force_n[0]) >= FOOT_FT_RANGE_FXY_N || fabsf(out->force_n[1]) >= FOOT_FT_RANGE_FXY_N;
  out->saturated_fz = clipped || fabsf(out->force_n[2]) >= FOOT_FT_RANGE_FZ_N;
  out->saturated_torque = clipped;
  for (int i = 0; i < 3; ++i) {
    out->saturated_torque = out->saturated_torque || fabsf(out->torque_nm[i]) >= FOOT_FT_RANGE_TORQUE_NM;
  }
}

void foot_ft_start_tare(foot_ft *ft) {
  ft->tare_left = FOOT_FT_TARE_SAMPLES;
  ft->tare_count = 0;
  memset(ft->tare_sum, 0, sizeof ft->tare_sum);
}

bool foot_ft_tare_running(const foot_ft *ft) { return ft->tare_left > 0u; }

static void track_zero(foot_ft *ft, const float w[6], bool in_swing) {
  if (ft->tare_left > 0u) {
    for (int i = 0; i < 6; ++i) ft->tare_sum[i] += w[i];
    ft->tare_count++;
    if (--ft->tare_left == 0u) {
      for (int i = 0; i < 6; ++i) ft->zero[i] = ft->tare_sum[i] / (float)ft->tare_count;
    }
    return;
  }
  if (!in_swing) {
    ft->swing_run = 0;
    return;
  }
  if (ft->swing_run < FOOT_FT_REZERO_SETTLE_SAMPLES) {
    ft->swing_run++;
    return;
  }
  float r[6], force2 = 0.0f;
  for (int i = 0; i < 6; ++i) r[i] = w[i] - ft->zero[i];
  for (int i = 0; i < 3; ++i) force2 += r[i] * r[i];
  /* Torque limit scales with the force limit over a 5 cm lever (the sole half-length). */
  float torque_limit = ft->rezero_limit_n * 0.05f, torque2 = 0.0f;
  for (int i = 3; i < 6; ++i) torque2 += r[i] * r[i];
  if (force2 > ft->rezero_limit_n * ft->rezero_limit_n || torque2 > torque_limit * torque_limit) {
    ft->rezero_rejects++;
    return;
  }
  for (int i = 0; i < 6; ++i) ft->zero[i] += FOOT_FT_REZERO_GAIN * r[i];
}

void foot_ft_update(foot_ft *ft, const float bridge[6], bool in_swing, foot_wrench *out) {
  float w[6]; /* C (x - x0) does not depend on the zero: one 6x6 product for both steps */
  calibrated(ft, bridge, w);
  track_zero(ft, w, in_swing);
  wrench_from(ft, bridge, w, out);
}
