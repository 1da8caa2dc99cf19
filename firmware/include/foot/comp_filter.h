/* The paper's complementary filter (Valsecchi et al. 2020, Sec. II-B-1, eq. 1-2, Table I),
 * one instance per IMU, float32. Estimates q_FW' (IMU body frame F to the drifting world
 * frame W' whose z axis is up; yaw is unobservable and corrected on the host):
 *   1. gyro bias low-pass:  b <- (1 - alpha_b) b + alpha_b w           (eq. 1)
 *   2. integration of the bias-corrected rate: q <- q (x) exp((w - b) dt / 2)
 *   3. if | |a| - 1 g | <= beta_a: a_W' = q a q*, dq_acc = shortest arc a_W' -> [0 0 1],
 *      dq_corr = SLERP(q_I, dq_acc; alpha_a)                            (eq. 2)
 *      q <- dq_corr (x) q
 * alpha_b and alpha_a come from the stance or the swing set depending on the contact state.
 * Units: angular rate rad/s, specific force g, time s. */
#ifndef FOOT_COMP_FILTER_H
#define FOOT_COMP_FILTER_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/quat.h"

typedef struct {
  float alpha_b; /* gyro-bias gain, eq. 1 */
  float alpha_a; /* SLERP coefficient, eq. 2 */
} foot_cf_gains;

typedef struct {
  foot_cf_gains stance, swing;
  float beta_a_g; /* accelerometer acceptance band around 1 g */
} foot_cf_params;

/* Table I: stance alpha_b 0.001, alpha_a 0.02; swing alpha_b 0.0, alpha_a 0.005; beta_a 0.1. */
void foot_cf_params_default(foot_cf_params *p);

/* Accelerometer samples averaged for the initial attitude. */
#define FOOT_CF_INIT_SAMPLES 50u

typedef struct {
  foot_quat q;         /* q_FW' */
  float bias_radps[3]; /* F b_w */
  bool initialised;
  bool accel_accepted; /* last update used the accelerometer */
  uint16_t init_count;
  float init_sum_g[3];
} foot_cf;

void foot_cf_reset(foot_cf *f);
/* One IMU sample in two steps, so a caller can service SPI between them: propagate = bias
 * and gyro integration (true once initialised; false: the sample went into the initial
 * gravity mean and correct() must not follow), correct = the accelerometer correction with
 * its gate. Until FOOT_CF_INIT_SAMPLES accelerometer samples are averaged the filter only
 * accumulates them; then q starts at the attitude of the mean gravity. */
bool foot_cf_propagate(foot_cf *f, const foot_cf_params *p, bool stance, const float gyro_radps[3],
                       const float accel_g[3], float dt_s);
void foot_cf_correct(foot_cf *f, const foot_cf_params *p, bool stance, const float accel_g[3]);

#endif
