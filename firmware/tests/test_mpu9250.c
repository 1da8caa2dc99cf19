/* MPU-9250 driver against the register model: bring-up, identity, read-back, stuck data,
 * health check, SPI failure, and recovery from each. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "foot/mpu9250.h"
#include "foot_native.h"
#include "model_mpu9250.h"

typedef struct {
  mpu_model model;
  foot_mpu9250 imu;
  foot_imu_sample sample;
  uint32_t fresh;
} rig;

static rig r;

static int setup(void **state) {
  (void)state;
  foot_native_reset();
  mpu_model_init(&r.model, MPU9250_ID, 42u);
  mpu_model_attach(&r.model, FOOT_SPI_IMU_SOLE);
  foot_mpu9250_init(&r.imu, FOOT_SPI_IMU_SOLE);
  r.fresh = 0;
  return 0;
}

/* One 1 ms step of the driver, as the application runs it (begin, then end). */
static bool step(bool slow_allowed) {
  return foot_mpu9250_begin(&r.imu, slow_allowed) && foot_mpu9250_end(&r.imu, &r.sample);
}

static void run_ticks(uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) {
    mpu_model_sample(&r.model);
    if (step(true)) r.fresh++;
  }
}

/* Bring-up takes the reset wait plus one tick per config step and the identity check. */
#define BRINGUP_TICKS (MPU9250_RESET_WAIT_TICKS + 15u)

static void test_happy_path(void **state) {
  (void)state;
  r.model.accel_g[0] = 0.25f;
  r.model.accel_g[2] = 0.9f;
  r.model.gyro_dps[1] = 90.0f;
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_mpu9250_ok(&r.imu));
  assert_int_equal(r.model.regs[MPU9250_PWR_MGMT_1], 0x01);
  assert_int_equal(r.model.regs[MPU9250_USER_CTRL], 0x10);
  assert_int_equal(r.model.regs[MPU9250_CONFIG], 0x01);
  assert_int_equal(r.model.regs[MPU9250_SMPLRT_DIV], 0x00);
  assert_int_equal(r.model.regs[MPU9250_GYRO_CONFIG], 0x18);
  assert_int_equal(r.model.regs[MPU9250_ACCEL_CONFIG], 0x18);
  assert_int_equal(r.model.regs[MPU9250_ACCEL_CONFIG2], 0x01);
  uint32_t before = r.fresh;
  run_ticks(1000);
  assert_true(r.fresh - before >= 990u); /* every tick except health-check ticks */
  assert_true(fabsf(r.sample.accel_g[0] - 0.25f) < 3.0f / 2048.0f);
  assert_true(fabsf(r.sample.accel_g[2] - 0.9f) < 3.0f / 2048.0f);
  assert_true(fabsf(r.sample.gyro_radps[1] - 90.0f * 3.14159265f / 180.0f) < 0.003f);
  assert_true(fabsf(r.sample.temp_c - 30.0f) < 0.01f);
  assert_int_equal(r.imu.counters.faults, 0);
  assert_int_equal(r.model.slow_violations, 0); /* registers only at the slow clock */
  assert_int_equal(r.model.resets, 1);          /* exactly one H_RESET */
}

static void test_mpu9255_identity_accepted(void **state) {
  (void)state;
  r.model.who_am_i = MPU9255_ID;
  mpu_model_reset_regs(&r.model);
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_mpu9250_ok(&r.imu));
  assert_int_equal(r.imu.who_am_i, MPU9255_ID);
}

static void test_wrong_who_am_i_then_recovery(void **state) {
  (void)state;
  r.model.who_am_i = 0x68u; /* an MPU-6050 answering */
  mpu_model_reset_regs(&r.model);
  run_ticks(3u * BRINGUP_TICKS);
  assert_false(foot_mpu9250_ok(&r.imu));
  assert_true(r.imu.counters.id_errors >= 2u);
  assert_int_equal(r.imu.last_fault, MPU9250_FAULT_WHO_AM_I);
  r.model.who_am_i = MPU9250_ID; /* the right part answers again (after its next reset) */
  run_ticks(2u * BRINGUP_TICKS);
  assert_true(foot_mpu9250_ok(&r.imu));
}

static void test_readback_mismatch_then_recovery(void **state) {
  (void)state;
  r.model.ignore_writes[MPU9250_GYRO_CONFIG] = true;
  run_ticks(2u * BRINGUP_TICKS);
  assert_false(foot_mpu9250_ok(&r.imu));
  assert_true(r.imu.counters.readback_errors >= 1u);
  assert_int_equal(r.imu.last_fault, MPU9250_FAULT_READBACK);
  r.model.ignore_writes[MPU9250_GYRO_CONFIG] = false;
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_mpu9250_ok(&r.imu));
}

static void test_stuck_data_then_recovery(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS + 10u);
  assert_true(foot_mpu9250_ok(&r.imu));
  r.model.stuck = true;
  uint32_t fresh_before = r.fresh;
  run_ticks(MPU9250_STUCK_LIMIT + 2u);
  assert_false(foot_mpu9250_ok(&r.imu));
  assert_int_equal(r.imu.counters.stuck_events, 1);
  assert_true(r.fresh - fresh_before <= 1u); /* repeated bursts are not passed on */
  r.model.stuck = false;
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_mpu9250_ok(&r.imu));
  assert_int_equal(r.imu.counters.reinits, 1);
}

static void test_single_duplicate_is_not_a_fault(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS + 10u);
  r.model.stuck = true;
  run_ticks(3);
  r.model.stuck = false;
  run_ticks(10);
  assert_true(foot_mpu9250_ok(&r.imu));
  assert_int_equal(r.imu.counters.faults, 0);
  assert_true(r.imu.counters.duplicates >= 3u);
}

static void test_health_check_catches_silent_reset(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS + 10u);
  mpu_model_reset_regs(&r.model); /* brown-out: registers back to defaults */
  run_ticks(10u * MPU9250_HEALTH_PERIOD_TICKS);
  assert_true(r.imu.counters.health_errors >= 1u);
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_mpu9250_ok(&r.imu));
  assert_int_equal(r.model.regs[MPU9250_GYRO_CONFIG], 0x18);
}

static void test_health_check_waits_for_a_slow_slot(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS + 10u);
  mpu_model_reset_regs(&r.model);
  for (int i = 0; i < 1000; ++i) {
    mpu_model_sample(&r.model);
    (void)step(false);
    assert_false(r.imu.used_slow);
  }
  assert_int_equal(r.imu.counters.health_errors, 0); /* held back, not lost */
  mpu_model_sample(&r.model);
  (void)step(true);
  assert_true(r.imu.used_slow); /* the overdue check runs on the first allowed tick */
  run_ticks(10u * MPU9250_HEALTH_PERIOD_TICKS);
  assert_true(r.imu.counters.health_errors >= 1u);
}

static void test_spi_failure_then_recovery(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  foot_native_spi_fail(FOOT_SPI_IMU_SOLE, true);
  run_ticks(5);
  assert_false(foot_mpu9250_ok(&r.imu));
  assert_true(r.imu.counters.spi_errors >= 1u);
  foot_native_spi_fail(FOOT_SPI_IMU_SOLE, false);
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_mpu9250_ok(&r.imu));
}

static void test_absent_device_never_comes_up(void **state) {
  (void)state;
  foot_native_reset(); /* nothing on the chip select: MISO floats high */
  foot_mpu9250_init(&r.imu, FOOT_SPI_IMU_SHANK);
  for (int i = 0; i < 500; ++i) (void)step(true);
  assert_false(foot_mpu9250_ok(&r.imu));
  assert_true(r.imu.counters.id_errors >= 1u);
}

static void test_decode_signs_and_scales(void **state) {
  (void)state;
  const uint8_t burst[14] = {0xF8, 0x00, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xFF, 0xF0, 0x00, 0x00};
  foot_imu_sample s;
  foot_mpu9250_decode(burst, &s);
  assert_true(fabsf(s.accel_g[0] + 1.0f) < 1e-6f); /* 0xF800 = -2048 LSB = -1 g */
  assert_true(fabsf(s.accel_g[1] - 1.0f) < 1e-6f);
  assert_true(fabsf(s.temp_c - 21.0f) < 1e-6f);
  assert_int_equal(s.gyro_raw[1], -16);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_happy_path, setup),
      cmocka_unit_test_setup(test_mpu9255_identity_accepted, setup),
      cmocka_unit_test_setup(test_wrong_who_am_i_then_recovery, setup),
      cmocka_unit_test_setup(test_readback_mismatch_then_recovery, setup),
      cmocka_unit_test_setup(test_stuck_data_then_recovery, setup),
      cmocka_unit_test_setup(test_single_duplicate_is_not_a_fault, setup),
      cmocka_unit_test_setup(test_health_check_catches_silent_reset, setup),
      cmocka_unit_test_setup(test_health_check_waits_for_a_slow_slot, setup),
      cmocka_unit_test_setup(test_spi_failure_then_recovery, setup),
      cmocka_unit_test_setup(test_absent_device_never_comes_up, setup),
      cmocka_unit_test(test_decode_signs_and_scales),
  };
  return cmocka_run_group_tests_name("firmware_mpu9250", tests, NULL, NULL);
}
