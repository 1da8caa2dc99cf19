/* Complementary filter (eq. 1-2, Table I) on synthetic IMU data with known truth. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "foot/comp_filter.h"
#include "test_helpers.h"

#define DT 0.001f

static foot_cf_params params;
static foot_cf f;

static int setup(void **state) {
  (void)state;
  foot_cf_params_default(&params);
  foot_cf_reset(&f);
  return 0;
}

/* One IMU sample, as the application feeds it (propagate, then correct once initialised). */
static void cf_update(foot_cf *filter, const foot_cf_params *p, bool stance, const float gyro_radps[3],
                      const float accel_g[3], float dt_s) {
  if (foot_cf_propagate(filter, p, stance, gyro_radps, accel_g, dt_s)) foot_cf_correct(filter, p, stance, accel_g);
}

/* Accelerometer reading of a static IMU with attitude q (specific force = +1 g up). */
static void static_accel(foot_quat q, float a[3]) {
  const float up[3] = {0, 0, 1};
  foot_quat_rotate(quat_conj(q), up, a);
}

static void init_level(void) {
  const float level[3] = {0, 0, 1}, still[3] = {0, 0, 0};
  for (unsigned i = 0; i < FOOT_CF_INIT_SAMPLES; ++i) cf_update(&f, &params, true, still, level, DT);
  assert_true(f.initialised);
}

/* Tilt error: angle between the estimated and true direction of gravity in F. */
static double tilt_error(foot_quat truth) {
  float est_up[3], true_up[3];
  const float up[3] = {0, 0, 1};
  foot_quat_rotate(quat_conj(f.q), up, est_up);
  foot_quat_rotate(quat_conj(truth), up, true_up);
  double d = (double)(est_up[0] * true_up[0] + est_up[1] * true_up[1] + est_up[2] * true_up[2]);
  return acos(d > 1.0 ? 1.0 : d);
}

static void test_table_one_defaults(void **state) {
  (void)state;
  assert_near(params.stance.alpha_b, 0.001f, 0);
  assert_near(params.swing.alpha_b, 0.0f, 0);
  assert_near(params.stance.alpha_a, 0.02f, 0);
  assert_near(params.swing.alpha_a, 0.005f, 0);
  assert_near(params.beta_a_g, 0.1f, 0);
}

static void test_initialised_from_mean_accel(void **state) {
  (void)state;
  foot_quat truth = foot_quat_mul(quat_axis_angle(0, 1, 0, -8.0 * DEG), quat_axis_angle(1, 0, 0, 12.0 * DEG));
  float a[3];
  static_accel(truth, a);
  const float still[3] = {0, 0, 0};
  for (unsigned i = 0; i < FOOT_CF_INIT_SAMPLES; ++i) {
    assert_false(f.initialised);
    float noisy[3] = {a[0] + ((i % 2) ? 0.01f : -0.01f), a[1], a[2]}; /* zero-mean noise */
    cf_update(&f, &params, true, still, noisy, DT);
  }
  assert_true(f.initialised);
  assert_true(tilt_error(truth) < 0.01 * DEG);
}

static void test_static_tilt_converges_in_stance(void **state) {
  (void)state;
  init_level(); /* start from the wrong attitude: level */
  foot_quat truth = foot_quat_mul(quat_axis_angle(0, 1, 0, 15.0 * DEG), quat_axis_angle(1, 0, 0, -20.0 * DEG));
  float a[3];
  static_accel(truth, a);
  const float still[3] = {0, 0, 0};
  for (int i = 0; i < 2000; ++i) cf_update(&f, &params, true, still, a, DT);
  assert_true(f.accel_accepted);
  assert_true(tilt_error(truth) < 0.1 * DEG);
  /* Inclination of the surface normal (yaw-free, so comparable) equals the true one. */
  float n[3], n_true[3];
  const float up[3] = {0, 0, 1};
  foot_quat_rotate(f.q, up, n); /* the sole's z axis in W' */
  foot_quat_rotate(truth, up, n_true);
  assert_near(acos((double)n[2]), acos((double)n_true[2]), 0.1 * DEG);
}

static void test_constant_rate_integration(void **state) {
  (void)state;
  init_level();
  /* Yaw at 0.5 rad/s for 2 s: gravity stays vertical, so only the gyro moves q. */
  const float rate[3] = {0, 0, 0.5f}, up[3] = {0, 0, 1};
  for (int i = 0; i < 2000; ++i) cf_update(&f, &params, false, rate, up, DT);
  assert_near(quat_distance(f.q, quat_axis_angle(0, 0, 1, 1.0)), 0.0, 1e-3);
  /* Roll at 0.3 rad/s for 1 s in swing with a consistent accelerometer. */
  foot_cf_reset(&f);
  init_level();
  const float roll_rate[3] = {0.3f, 0, 0};
  for (int i = 1; i <= 1000; ++i) {
    float a[3];
    static_accel(quat_axis_angle(1, 0, 0, 0.3 * i * (double)DT), a);
    cf_update(&f, &params, false, roll_rate, a, DT);
  }
  assert_true(quat_distance(f.q, quat_axis_angle(1, 0, 0, 0.3)) < 0.1 * DEG);
}

static void test_bias_converges_with_table_one_gains(void **state) {
  (void)state;
  init_level();
  const float bias[3] = {0.01f, -0.02f, 0.005f}, up[3] = {0, 0, 1};
  for (int i = 0; i < 5000; ++i) cf_update(&f, &params, true, bias, up, DT);
  /* (1 - 0.001)^5000 = e^-5: within 1 % of the true bias after 5 s in stance. */
  for (int k = 0; k < 3; ++k) assert_near(f.bias_radps[k], bias[k], 0.01 * fabs((double)bias[k]));
  assert_true(tilt_error(foot_quat_identity()) < 0.5 * DEG);
  /* Swing: alpha_b = 0 freezes the estimate. */
  float frozen[3] = {f.bias_radps[0], f.bias_radps[1], f.bias_radps[2]};
  const float other[3] = {0.5f, 0.5f, 0.5f};
  for (int i = 0; i < 100; ++i) cf_update(&f, &params, false, other, up, DT);
  for (int k = 0; k < 3; ++k) assert_near(f.bias_radps[k], frozen[k], 0);
}

static void test_swing_ignores_accel_beyond_beta(void **state) {
  (void)state;
  init_level();
  foot_quat tilted = quat_axis_angle(1, 0, 0, 20.0 * DEG);
  float a[3];
  static_accel(tilted, a);
  const float still[3] = {0, 0, 0};
  float hard[3] = {a[0] * 1.3f, a[1] * 1.3f, a[2] * 1.3f}; /* 1.3 g: foot accelerating */
  for (int i = 0; i < 500; ++i) cf_update(&f, &params, false, still, hard, DT);
  assert_false(f.accel_accepted);
  assert_near(quat_distance(f.q, foot_quat_identity()), 0.0, 1e-6);
  float soft[3] = {a[0] * 1.05f, a[1] * 1.05f, a[2] * 1.05f}; /* inside beta_a = 0.1 g */
  for (int i = 0; i < 500; ++i) cf_update(&f, &params, false, still, soft, DT);
  assert_true(f.accel_accepted);
  assert_true(quat_distance(f.q, foot_quat_identity()) > 5.0 * DEG);
  /* Swing correction is slower than stance (alpha_a 0.005 vs 0.02). */
  assert_true(quat_distance(f.q, tilted) > 1.0 * DEG);
}

static void test_stance_swing_switch_is_continuous(void **state) {
  (void)state;
  init_level();
  float a[3];
  static_accel(quat_axis_angle(0, 1, 0, 10.0 * DEG), a);
  const float rate[3] = {0.01f, 0, 0};
  for (int i = 0; i < 100; ++i) cf_update(&f, &params, true, rate, a, DT);
  foot_quat before = f.q;
  cf_update(&f, &params, true, rate, a, DT);
  double stance_step = quat_distance(before, f.q);
  float bias_before[3] = {f.bias_radps[0], f.bias_radps[1], f.bias_radps[2]};
  foot_quat at_switch = f.q;
  cf_update(&f, &params, false, rate, a, DT);
  double switch_step = quat_distance(at_switch, f.q);
  /* No jump: the first swing step moves less than a stance step (smaller alpha_a), and
   * the bias carries over unchanged (alpha_b = 0 in swing). */
  assert_true(switch_step <= stance_step + 1e-6);
  assert_true(switch_step < 0.05 * DEG);
  for (int k = 0; k < 3; ++k) assert_near(f.bias_radps[k], bias_before[k], 0);
  foot_quat s = f.q;
  cf_update(&f, &params, true, rate, a, DT);
  assert_true(quat_distance(s, f.q) < 0.05 * DEG);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_table_one_defaults, setup),
      cmocka_unit_test_setup(test_initialised_from_mean_accel, setup),
      cmocka_unit_test_setup(test_static_tilt_converges_in_stance, setup),
      cmocka_unit_test_setup(test_constant_rate_integration, setup),
      cmocka_unit_test_setup(test_bias_converges_with_table_one_gains, setup),
      cmocka_unit_test_setup(test_swing_ignores_accel_beyond_beta, setup),
      cmocka_unit_test_setup(test_stance_swing_switch_is_continuous, setup),
  };
  return cmocka_run_group_tests_name("firmware_comp_filter", tests, NULL, NULL);
}
