/* Six strain-gauge bridges -> wrench at the ankle centre in the foot frame F:
 *   w = C (x - x0) - w_zero,   w = (Fx, Fy, Fz [N], Mx, My, Mz [Nm])
 * C and x0 come from the config page; w_zero is set by tare (mean over a window with the
 * foot unloaded) and slowly re-zeroed while the foot is in swing, but only while the
 * residual stays within the re-zero limit (a swing foot touching something is not drift).
 * Saturation flags at the sensor's range: 400 N (x, y), 1000 N (z), 10 Nm; a bridge
 * within 1 % of the ADC full scale saturates all three (the clipped axis is unknown). */
#ifndef FOOT_FT_SENSOR_H
#define FOOT_FT_SENSOR_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/config.h"

#define FOOT_FT_RANGE_FXY_N 400.0f
#define FOOT_FT_RANGE_FZ_N 1000.0f
#define FOOT_FT_RANGE_TORQUE_NM 10.0f
#define FOOT_FT_BRIDGE_CLIP 0.99f
#define FOOT_FT_TARE_SAMPLES 200u /* 0.5 s of 400 Hz wrench samples */
/* Re-zero starts after this many consecutive swing samples (0.1 s at 400 Hz) ... */
#define FOOT_FT_REZERO_SETTLE_SAMPLES 40u
/* ... and follows the residual with this gain per sample (time constant 0.25 s). */
#define FOOT_FT_REZERO_GAIN 0.01f
#define FOOT_FT_REZERO_LIMIT_DEFAULT_N 20.0f

typedef struct {
  float force_n[3];
  float torque_nm[3];
  bool saturated_fxy, saturated_fz, saturated_torque;
} foot_wrench;

typedef struct {
  float cal[36];
  float bridge_offset[6];
  float zero[6];        /* w_zero, N and Nm */
  float rezero_limit_n; /* residual force beyond which swing re-zero pauses */
  uint16_t tare_left;   /* samples still to average; 0 = no tare running */
  uint16_t tare_count;
  float tare_sum[6];
  uint16_t swing_run;
  uint32_t rezero_rejects; /* swing samples with a residual beyond the limit */
} foot_ft;

void foot_ft_init(foot_ft *ft, const foot_config *cfg);
void foot_ft_start_tare(foot_ft *ft);
bool foot_ft_tare_running(const foot_ft *ft);
/* One sample of normalised bridge values (mean of the conversions of one frame): fed to the
 * running tare and to the swing re-zero, then the wrench against the (updated) zero. */
void foot_ft_update(foot_ft *ft, const float bridge[6], bool in_swing, foot_wrench *out);

#endif
