/* The application end to end on the native port: sensor models in, CAN frames out,
 * decoded by the protocol library as the host would. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "bench_rig.h"
#include "foot/config.h"
#include "foot/crc32.h"
#include "foot_native.h"
#include "test_helpers.h"

#define BRINGUP 200u
#define STATE_LH 0x023u
#define HEARTBEAT_LH 0x063u

static void test_streams_as_configured_node(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(BRINGUP);
  memset(R.frames_seen, 0, sizeof R.frames_seen);
  rig_run(1000);
  assert_int_equal(R.host_errors, 0);
  assert_int_equal(R.frames_seen[STATE_LH], 400); /* 400 Hz */
  assert_int_equal(R.frames_seen[HEARTBEAT_LH], 10);
  assert_int_equal(R.frames_seen[0x021] + R.frames_seen[0x022] + R.frames_seen[0x024], 0);
  assert_int_equal(foot_native_can_node(), 3);
  assert_near(rig_value(STATE_LH, "OrientationValid"), 1, 0);
  assert_near(rig_value(STATE_LH, "ShankValid"), 1, 0);
  assert_near(rig_value(STATE_LH, "WrenchValid"), 1, 0);
  assert_near(rig_value(STATE_LH, "Fault_Config"), 0, 0);
  assert_near(rig_value(STATE_LH, "Fault_ImuSole") + rig_value(STATE_LH, "Fault_Adc"), 0, 0);
  assert_true(rig_value(STATE_LH, "AdcSamples") >= 2 && rig_value(STATE_LH, "AdcSamples") <= 3);
  assert_near(rig_value(HEARTBEAT_LH, "NodeId"), 3, 0);
  assert_near(rig_value(HEARTBEAT_LH, "ConfigValid"), 1, 0);
  assert_near(rig_value(HEARTBEAT_LH, "ImuSoleOk") + rig_value(HEARTBEAT_LH, "AdcOk"), 2, 0);
  assert_near(rig_value(HEARTBEAT_LH, "StateRate_hz"), 400, 0);
  assert_near(rig_value(HEARTBEAT_LH, "TickCyclesMean"), 100, 0); /* native counter: 100 per read */
  assert_true(foot_native_watchdog_kicks() >= 1200u);
  assert_int_equal(foot_native_watchdog_timeout_ms(), FOOT_WATCHDOG_MS);
}

static void test_erased_config_runs_on_defaults_with_fault(void **state) {
  (void)state;
  rig_boot(0);
  rig_run(BRINGUP);
  assert_true(R.frames_seen[0x021] > 0u);
  assert_near(rig_value(0x021, "Fault_Config"), 1, 0);
  assert_near(rig_value(0x061, "ConfigValid"), 0, 0);
}

static void test_wrench_and_contact(void **state) {
  (void)state;
  rig_boot(3);
  rig_set_wrench(12, -30, 200, 0.5, -1, 0.25);
  rig_run(BRINGUP);
  assert_near(rig_value(STATE_LH, "Force_X"), 12, 0.05);
  assert_near(rig_value(STATE_LH, "Force_Y"), -30, 0.05);
  assert_near(rig_value(STATE_LH, "Force_Z"), 200, 0.1);
  assert_near(rig_value(STATE_LH, "Torque_Y"), -1, 0.002);
  assert_near(rig_value(STATE_LH, "Contact"), 1, 0);
  rig_set_wrench(0, 0, 5, 0, 0, 0);
  rig_run(20);
  assert_near(rig_value(STATE_LH, "Contact"), 0, 0);
  rig_set_wrench(0, 0, 1100, 0, 0, 0);
  rig_run(20);
  assert_near(rig_value(STATE_LH, "Saturated_Fz"), 1, 0);
  assert_near(rig_value(STATE_LH, "Saturated_Fxy"), 0, 0);
}

static void test_contact_hint_changes_hysteresis(void **state) {
  (void)state;
  rig_boot(3);
  rig_set_wrench(0, 0, 60, 0, 0, 0);
  rig_run(BRINGUP);
  rig_set_wrench(0, 0, 30, 0, 0, 0); /* between off (20 N) and on (40 N) */
  rig_run(20);
  assert_near(rig_value(STATE_LH, "Contact"), 1, 0); /* held by hysteresis */
  const char *hint[] = {"Hint_LH"};
  const double swing[] = {1};
  assert_true(rig_send(0x03F, hint, swing, 1));
  rig_run(20);
  assert_near(rig_value(STATE_LH, "Contact"), 0, 0);
  assert_near(rig_value(STATE_LH, "ContactHint"), 1, 0);
  rig_run(200); /* the hint expires after 100 ms */
  assert_near(rig_value(STATE_LH, "ContactHint"), 0, 0);
}

static void test_modes_and_rates(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(BRINGUP);
  const char *names[] = {"Command", "Mode", "StateRate_hz", "RawRate_hz"};
  const double raw[] = {1, 2, 100, 250};
  assert_true(rig_send(0x073, names, raw, 4));
  rig_run(1);
  memset(R.frames_seen, 0, sizeof R.frames_seen);
  rig_run(1000);
  assert_int_equal(R.frames_seen[STATE_LH], 100);
  assert_int_equal(R.frames_seen[0x043], 250);
  assert_int_equal(R.frames_seen[0x053], 250);
  assert_near(rig_value(0x053, "Bridge0"), R.adc.base_code[0], 20);
  assert_near(rig_value(0x043, "SoleAccel_Z"), 9.80665, 0.02);
  const double idle[] = {1, 0, 400, 0};
  assert_true(rig_send(0x07F, names, idle, 4)); /* broadcast */
  rig_run(1);
  memset(R.frames_seen, 0, sizeof R.frames_seen);
  rig_run(500);
  assert_int_equal(R.frames_seen[STATE_LH], 0);
  assert_int_equal(R.frames_seen[HEARTBEAT_LH], 5);
  const double bad_rate[] = {1, 1, 300, 0}; /* 300 Hz is not offered */
  assert_true(rig_send(0x073, names, bad_rate, 4));
  rig_run(200);
  assert_int_equal(R.frames_seen[STATE_LH], 0);
}

static void test_time_sync_sets_sample_time(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(BRINGUP);
  const char *names[] = {"HostTime_us"};
  const double t[] = {5000000000.0};
  assert_true(rig_send(0x01F, names, t, 1));
  rig_run(100);
  /* 100 ms later, on the host clock (u32 wraps at 2^32 us) */
  double expect = fmod(5000000000.0 + 100000.0, 4294967296.0);
  assert_near(rig_value(STATE_LH, "SampleTime_us"), expect, 2000);
}

/* Regression (fuzzing, issue 18): the host time offset was computed and applied in int64_t,
 * which overflows (undefined; UBSan in build/sanitize) for host times near 2^63 and 2^64.
 * The offset is modular now: SampleTime_us is the host time mod 2^32 whatever it is. */
static void test_time_sync_at_the_top_of_the_u64_range(void **state) {
  (void)state;
  const double host_times[] = {9223372036854775808.0 /* 2^63 */,
                               18446744073709549568.0 /* largest double below 2^64 */};
  for (int k = 0; k < 2; ++k) {
    rig_boot(3);
    rig_run(BRINGUP);
    const char *names[] = {"HostTime_us"};
    assert_true(rig_send(0x01F, names, &host_times[k], 1));
    rig_run(100);
    const double expect = fmod(fmod(host_times[k], 4294967296.0) + 100000.0, 4294967296.0);
    assert_near(rig_value(STATE_LH, "SampleTime_us"), expect, 2000);
  }
}

static void test_tare_zeroes_unloaded_wrench(void **state) {
  (void)state;
  rig_boot(3);
  rig_set_wrench(3, -2, 35, 0.1, 0, 0);
  rig_run(BRINGUP);
  const char *names[] = {"Command"};
  const double tare[] = {2};
  assert_true(rig_send(0x073, names, tare, 1));
  rig_run(10);
  assert_near(rig_value(STATE_LH, "WrenchValid"), 0, 0);
  rig_run(600);
  assert_near(rig_value(STATE_LH, "WrenchValid"), 1, 0);
  assert_near(rig_value(STATE_LH, "Force_Z"), 0, 0.1);
  assert_near(rig_value(STATE_LH, "Force_X"), 0, 0.05);
}

static double param(uint8_t op, uint16_t id, double value, double *status) {
  return rig_param(0x083, op, id, value, status);
}

static void test_parameters(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(10);
  double st;
  assert_near(param(0, 0x0001, 0, &st), 0.001, 1e-9);
  assert_near(st, 0, 0);
  assert_near(param(1, 0x0010, 60, &st), 60, 0);
  assert_near(st, 0, 0);
  assert_near(R.app.contact.on_n, 60, 0);
  param(1, 0x0011, 70, &st); /* off above on */
  assert_near(st, 2, 0);
  param(1, 0x0200, 5, &st);
  assert_near(st, 2, 0);
  param(0, 0x7777, 0, &st);
  assert_near(st, 1, 0);
  param(1, 0x0201, 1, &st);
  assert_near(st, 3, 0);
  assert_near(param(0, 0x0201, 0, &st),
              FOOT_FW_VERSION_MAJOR * 65536.0 + FOOT_FW_VERSION_MINOR * 256.0 + FOOT_FW_VERSION_PATCH, 0);
  param(2, 0, 0, &st);
  assert_near(st, 0, 0);
  foot_config saved;
  assert_int_equal(foot_config_load_pair(&saved, NULL), FOOT_CONFIG_OK);
  assert_near(saved.contact_on_n, 60, 0);
  assert_int_equal(saved.node_id, 3);
  foot_native_flash_fail_next();
  param(2, 0, 0, &st);
  assert_near(st, 4, 0);
}

static void test_corrupted_frame_is_counted_and_dropped(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(10);
  uint32_t rejected = R.app.rx_rejected;
  foot_can_frame bad = {0x073, 16, {0}};
  bad.data[3] = 2; /* a tare command with a wrong E2E CRC */
  assert_true(foot_native_can_push_rx(&bad));
  rig_run(5);
  assert_int_equal(R.app.rx_rejected, rejected + 1u);
  assert_false(foot_ft_tare_running(&R.app.ft)); /* not acted on */
  /* Somebody else's corrupted frame says nothing about this foot: no fault. */
  assert_near(rig_value(STATE_LH, "Fault_Can"), 0, 0);
  /* A frame for another foot never reaches the application (acceptance filter). */
  foot_can_frame other = {0x072, 16, {0}};
  assert_false(foot_native_can_push_rx(&other));
}

/* Runs ticks without taking frames off the TX queue, so the controller refuses them. */
static void run_without_draining(uint32_t ticks) {
  for (uint32_t i = 0; i < ticks; ++i) foot_app_tick(&R.app, foot_hal_wait_tick());
}

static void test_tx_refusal_raises_can_fault_until_the_bus_takes_frames(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(10);
  run_without_draining(FOOT_NATIVE_CAN_QUEUE * 3u); /* 400 Hz: the queue fills and overflows */
  assert_true(R.app.tx_failed > 0u);
  assert_true(foot_app_can_fault(&R.app));
  rig_run(1); /* the queue drains: FootState goes out again, still flagged */
  rig_run(FOOT_CAN_FAULT_HOLD_MS - 10u);
  assert_near(rig_value(STATE_LH, "Fault_Can"), 1, 0);
  rig_run(20); /* a quiet hold time later the flag clears by itself, no command needed */
  assert_near(rig_value(STATE_LH, "Fault_Can"), 0, 0);
  assert_false(foot_app_can_fault(&R.app));
}

static void test_reboot_command(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(10);
  const char *names[] = {"Command"};
  const double reboot[] = {3};
  assert_true(rig_send(0x073, names, reboot, 1));
  rig_run(1);
  assert_int_equal(foot_native_reboots(), 0);
  rig_run(1);
  assert_int_equal(foot_native_reboots(), 1);
}

static void test_imu_fault_flags_and_recovery(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(BRINGUP);
  R.sole.stuck = true;
  rig_run(50);
  assert_near(rig_value(STATE_LH, "Fault_ImuSole"), 1, 0);
  assert_near(rig_value(STATE_LH, "OrientationValid"), 0, 0);
  assert_near(rig_value(STATE_LH, "ShankValid"), 1, 0);
  R.sole.stuck = false;
  rig_run(BRINGUP);
  assert_near(rig_value(STATE_LH, "OrientationValid"), 1, 0);
  rig_run(100);
  assert_true(rig_value(HEARTBEAT_LH, "ImuSoleFaults") >= 1);
  assert_true(rig_value(HEARTBEAT_LH, "Reinits") >= 1);
}

static void test_sole_orientation_from_tilted_foot(void **state) {
  (void)state;
  rig_boot(3);
  double roll = 10.0 * DEG;
  R.sole.accel_g[0] = 0.0f;
  R.sole.accel_g[1] = (float)sin(roll);
  R.sole.accel_g[2] = (float)cos(roll);
  rig_set_wrench(0, 0, 150, 0, 0, 0);
  rig_run(3000);
  foot_quat q = {(float)rig_value(STATE_LH, "SoleQuat_W"), (float)rig_value(STATE_LH, "SoleQuat_X"),
                 (float)rig_value(STATE_LH, "SoleQuat_Y"), (float)rig_value(STATE_LH, "SoleQuat_Z")};
  /* Inclination of the sole normal = the roll of the foot. */
  const float up[3] = {0, 0, 1};
  float n[3];
  foot_quat_rotate(foot_quat_normalize(q), up, n);
  assert_near(acos((double)n[2]), roll, 0.1 * DEG);
  assert_near(rig_value(STATE_LH, "AccelAccepted"), 1, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_streams_as_configured_node),
      cmocka_unit_test(test_erased_config_runs_on_defaults_with_fault),
      cmocka_unit_test(test_wrench_and_contact),
      cmocka_unit_test(test_contact_hint_changes_hysteresis),
      cmocka_unit_test(test_modes_and_rates),
      cmocka_unit_test(test_time_sync_sets_sample_time),
      cmocka_unit_test(test_time_sync_at_the_top_of_the_u64_range),
      cmocka_unit_test(test_tare_zeroes_unloaded_wrench),
      cmocka_unit_test(test_parameters),
      cmocka_unit_test(test_corrupted_frame_is_counted_and_dropped),
      cmocka_unit_test(test_tx_refusal_raises_can_fault_until_the_bus_takes_frames),
      cmocka_unit_test(test_reboot_command),
      cmocka_unit_test(test_imu_fault_flags_and_recovery),
      cmocka_unit_test(test_sole_orientation_from_tilted_foot),
  };
  return cmocka_run_group_tests_name("firmware_app", tests, NULL, NULL);
}
