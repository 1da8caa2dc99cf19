/* F/T: calibration matrix and offsets, tare, swing re-zero within limits, saturation. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "foot/ft_sensor.h"
#include "test_helpers.h"

static foot_config cfg;
static foot_ft ft;

static int setup(void **state) {
  (void)state;
  foot_config_defaults(&cfg);
  foot_ft_init(&ft, &cfg);
  return 0;
}

static void test_nominal_calibration(void **state) {
  (void)state;
  const float x[6] = {0.25f, -0.125f, 0.1f, 0.05f, 0, -0.5f};
  foot_wrench w;
  foot_ft_update(&ft, x, false, &w);
  assert_near(w.force_n[0], 200.0, 1e-3);
  assert_near(w.force_n[1], -100.0, 1e-3);
  assert_near(w.force_n[2], 200.0, 1e-3);
  assert_near(w.torque_nm[0], 1.0, 1e-5);
  assert_near(w.torque_nm[2], -10.0, 1e-5);
  assert_false(w.saturated_fxy);
  assert_false(w.saturated_fz);
  assert_true(w.saturated_torque); /* |Mz| reached the 10 Nm range */
}

static void test_full_matrix_and_offsets(void **state) {
  (void)state;
  for (int i = 0; i < 36; ++i) cfg.cal[i] = (float)((i * 7) % 11) - 5.0f;
  for (int i = 0; i < 6; ++i) cfg.bridge_offset[i] = 0.01f * (float)i;
  foot_ft_init(&ft, &cfg);
  const float x[6] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  foot_wrench w;
  foot_ft_update(&ft, x, false, &w);
  for (int r = 0; r < 6; ++r) {
    double s = 0;
    for (int c = 0; c < 6; ++c) s += (double)cfg.cal[r * 6 + c] * ((double)x[c] - 0.01 * c);
    double got = r < 3 ? (double)w.force_n[r] : (double)w.torque_nm[r - 3];
    assert_near(got, s, 1e-4);
  }
}

static void test_saturation_flags_at_sensor_range(void **state) {
  (void)state;
  foot_wrench w;
  const float fx[6] = {0.5f, 0, 0, 0, 0, 0}; /* 400 N */
  foot_ft_update(&ft, fx, false, &w);
  assert_true(w.saturated_fxy);
  assert_false(w.saturated_fz);
  const float fz_below[6] = {0, 0, 0.49f, 0, 0, 0}; /* 980 N */
  foot_ft_update(&ft, fz_below, false, &w);
  assert_false(w.saturated_fz);
  const float fz[6] = {0, 0, 0.5f, 0, 0, 0};
  foot_ft_update(&ft, fz, false, &w);
  assert_true(w.saturated_fz);
  const float clipped[6] = {0, 0, 0, 0, 0.995f, 0}; /* a bridge at the ADC rail */
  foot_ft_update(&ft, clipped, false, &w);
  assert_true(w.saturated_fxy && w.saturated_fz && w.saturated_torque);
}

static void test_tare_zeroes_the_mean(void **state) {
  (void)state;
  foot_wrench w;
  const float unloaded[6] = {0.01f, -0.02f, 0.03f, 0.001f, 0.002f, -0.003f};
  foot_ft_start_tare(&ft);
  assert_true(foot_ft_tare_running(&ft));
  for (unsigned i = 0; i < FOOT_FT_TARE_SAMPLES; ++i) foot_ft_update(&ft, unloaded, false, &w);
  assert_false(foot_ft_tare_running(&ft));
  foot_ft_update(&ft, unloaded, false, &w);
  for (int i = 0; i < 3; ++i) {
    assert_near(w.force_n[i], 0.0, 1e-3);
    assert_near(w.torque_nm[i], 0.0, 1e-5);
  }
  const float loaded[6] = {0.01f, -0.02f, 0.13f, 0.001f, 0.002f, -0.003f};
  foot_ft_update(&ft, loaded, false, &w);
  assert_near(w.force_n[2], 200.0, 1e-2); /* 0.1 units * 2000 N */
}

static void test_swing_rezero_tracks_small_drift(void **state) {
  (void)state;
  foot_wrench w;
  const float drifted[6] = {0, 0, 0.005f, 0, 0, 0}; /* 10 N of drift, inside the 20 N limit */
  for (int i = 0; i < 2000; ++i) foot_ft_update(&ft, drifted, true, &w);
  foot_ft_update(&ft, drifted, false, &w);
  assert_near(w.force_n[2], 0.0, 0.01);
  assert_int_equal(ft.rezero_rejects, 0);
}

static void test_swing_rezero_ignores_contact_beyond_limit(void **state) {
  (void)state;
  foot_wrench w;
  const float touching[6] = {0, 0, 0.05f, 0, 0, 0}; /* 100 N: a swing foot hitting a step */
  for (int i = 0; i < 500; ++i) foot_ft_update(&ft, touching, true, &w);
  foot_ft_update(&ft, touching, false, &w);
  assert_near(w.force_n[2], 100.0, 1e-3);
  assert_true(ft.rezero_rejects > 0u);
}

static void test_no_rezero_in_stance_or_before_settling(void **state) {
  (void)state;
  foot_wrench w;
  const float drifted[6] = {0, 0, 0.005f, 0, 0, 0};
  for (int i = 0; i < 500; ++i) foot_ft_update(&ft, drifted, false, &w);
  for (unsigned i = 0; i < FOOT_FT_REZERO_SETTLE_SAMPLES; ++i) foot_ft_update(&ft, drifted, true, &w);
  foot_ft_update(&ft, drifted, false, &w);
  assert_near(w.force_n[2], 10.0, 1e-3);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_nominal_calibration, setup),
      cmocka_unit_test_setup(test_full_matrix_and_offsets, setup),
      cmocka_unit_test_setup(test_saturation_flags_at_sensor_range, setup),
      cmocka_unit_test_setup(test_tare_zeroes_the_mean, setup),
      cmocka_unit_test_setup(test_swing_rezero_tracks_small_drift, setup),
      cmocka_unit_test_setup(test_swing_rezero_ignores_contact_beyond_limit, setup),
      cmocka_unit_test_setup(test_no_rezero_in_stance_or_before_settling, setup),
  };
  return cmocka_run_group_tests_name("firmware_ft_sensor", tests, NULL, NULL);
}
