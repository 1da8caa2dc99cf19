/* ADS131M06 driver against the frame-level model: reset acknowledge, configuration with
 * input CRC, conversions, CRC errors, STATUS errors, stuck data, DRDY loss, recovery. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <stdint.h>
#include <cmocka.h>

#include "foot/ads131m06.h"
#include "foot_native.h"
#include "model_ads131m06.h"
#include "sf/e2e.h"

static ads_model m;
static foot_ads131m06 adc;
static foot_adc_sample sample;
static uint32_t fresh;

static int setup(void **state) {
  (void)state;
  foot_native_reset();
  ads_model_init(&m, 7u);
  ads_model_attach(&m);
  foot_ads131m06_init(&adc, FOOT_SPI_ADC, FOOT_PIN_ADC_DRDY, FOOT_PIN_ADC_SYNC_RESET);
  fresh = 0;
  const int32_t codes[6] = {4194304, -4194304, 1000, -1000, 8388000, -8388000};
  for (int i = 0; i < 6; ++i) m.base_code[i] = codes[i];
  return 0;
}

static void run_ticks(uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) {
    ads_model_tick(&m);
    if (foot_ads131m06_end(&adc, &sample)) fresh++;
  }
}

#define BRINGUP_TICKS 20u

static void test_crc_matches_datasheet_variant(void **state) {
  (void)state;
  /* CRC-16/CCITT-FALSE check value over "123456789". */
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  assert_int_equal(foot_ads131m06_crc(text, sizeof text), 0x29B1);
}

static void test_table_crc_equals_protocol_crc(void **state) {
  (void)state;
  uint8_t buf[64];
  uint32_t seed = 99u;
  for (unsigned n = 0; n <= sizeof buf; ++n) {
    for (unsigned i = 0; i < n; ++i) {
      seed = seed * 1103515245u + 12345u;
      buf[i] = (uint8_t)(seed >> 16);
    }
    assert_int_equal(foot_ads131m06_crc(buf, n), sf_crc16_ccitt(0xFFFFu, buf, n));
  }
}

static void test_happy_path(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_ads131m06_ok(&adc));
  assert_int_equal(m.regs[ADS131M06_REG_MODE], ADS131M06_MODE_VALUE);
  assert_int_equal(m.regs[ADS131M06_REG_CLOCK], ADS131M06_CLOCK_VALUE);
  assert_int_equal(adc.id & 0xFF00u, 0x2600u);
  uint32_t before = fresh;
  run_ticks(100);
  assert_int_equal(fresh - before, 100);
  for (int ch = 0; ch < 6; ++ch) {
    assert_true(labs((long)(sample.code[ch] - m.base_code[ch])) <= 20);
  }
  assert_true(fabsf(sample.norm[0] - 0.5f) < 1e-5f);
  assert_true(fabsf(sample.norm[1] + 0.5f) < 1e-5f);
  assert_int_equal(m.input_crc_errors, 0); /* every input frame carried a correct CRC */
  assert_int_equal(adc.counters.faults, 0);
  assert_int_equal(m.resets, 1); /* one pin reset */
}

static void test_background_read_path(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  uint32_t before = fresh;
  for (int i = 0; i < 50; ++i) {
    ads_model_tick(&m);
    foot_ads131m06_begin(&adc);
    assert_true(adc.pending);
    if (foot_ads131m06_end(&adc, &sample)) fresh++;
    assert_false(adc.pending);
  }
  assert_int_equal(fresh - before, 50);
  assert_true(labs((long)(sample.code[2] - m.base_code[2])) <= 20);
  m.no_drdy = true; /* no conversion: nothing is started */
  ads_model_tick(&m);
  (void)foot_ads131m06_end(&adc, &sample); /* consumes the last DRDY */
  foot_ads131m06_begin(&adc);
  assert_false(adc.pending);
}

static void test_wrong_id_then_recovery(void **state) {
  (void)state;
  m.id = 0x2403u; /* an ADS131M04 */
  run_ticks(2u * BRINGUP_TICKS);
  assert_false(foot_ads131m06_ok(&adc));
  assert_true(adc.counters.id_errors >= 1u);
  m.id = 0x2603u;
  run_ticks(2u * BRINGUP_TICKS);
  assert_true(foot_ads131m06_ok(&adc));
}

static void test_missing_reset_ack(void **state) {
  (void)state;
  m.reset_ack = 0x0000u;
  run_ticks(3u * BRINGUP_TICKS);
  assert_false(foot_ads131m06_ok(&adc));
  assert_true(adc.counters.reset_ack_errors >= 1u);
  assert_int_equal(adc.last_fault, ADS131M06_FAULT_RESET_ACK);
}

static void test_output_crc_error_drops_frame(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  uint32_t before = fresh;
  m.corrupt_output_frames = 3;
  run_ticks(10);
  assert_int_equal(adc.counters.crc_errors, 3);
  assert_int_equal(fresh - before, 7);  /* the three bad frames are dropped */
  assert_true(foot_ads131m06_ok(&adc)); /* a few bad frames are not a fault */
}

static void test_persistent_crc_errors_reinit(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  m.corrupt_output_frames = 1000;
  run_ticks(ADS131M06_CRC_FAULT_LIMIT + 1u);
  assert_false(foot_ads131m06_ok(&adc));
  assert_int_equal(adc.last_fault, ADS131M06_FAULT_CRC);
  m.corrupt_output_frames = 0;
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_ads131m06_ok(&adc));
}

static void test_input_crc_rejected_then_recovery(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  m.reject_input_crc = true; /* the chip reports CRC_ERR for our frames */
  run_ticks(5);
  assert_true(adc.counters.status_errors >= 1u);
  run_ticks(2u * BRINGUP_TICKS); /* meanwhile a re-init would fail on the WREG ack */
  m.reject_input_crc = false;
  run_ticks(2u * BRINGUP_TICKS);
  assert_true(foot_ads131m06_ok(&adc));
}

static void test_readback_mismatch_then_recovery(void **state) {
  (void)state;
  m.ignore_writes = true;
  run_ticks(2u * BRINGUP_TICKS);
  assert_false(foot_ads131m06_ok(&adc));
  assert_true(adc.counters.readback_errors >= 1u);
  m.ignore_writes = false;
  run_ticks(2u * BRINGUP_TICKS);
  assert_true(foot_ads131m06_ok(&adc));
}

static void test_stuck_data_then_recovery(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  m.stuck = true;
  run_ticks(ADS131M06_STUCK_LIMIT + 2u);
  assert_false(foot_ads131m06_ok(&adc));
  assert_int_equal(adc.counters.stuck_events, 1);
  m.stuck = false;
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_ads131m06_ok(&adc));
}

static void test_unexpected_device_reset_detected(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  m.regs[ADS131M06_REG_MODE] = 0x0510u; /* the chip reset itself: RESET flag, CRC off */
  run_ticks(2);
  assert_int_equal(adc.last_fault, ADS131M06_FAULT_STATUS);
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_ads131m06_ok(&adc));
}

static void test_drdy_loss_then_recovery(void **state) {
  (void)state;
  run_ticks(BRINGUP_TICKS);
  m.no_drdy = true;
  run_ticks(ADS131M06_DRDY_TIMEOUT_TICKS + 1u);
  assert_int_equal(adc.last_fault, ADS131M06_FAULT_DRDY);
  m.no_drdy = false;
  run_ticks(BRINGUP_TICKS);
  assert_true(foot_ads131m06_ok(&adc));
}

static void test_absent_device(void **state) {
  (void)state;
  foot_native_reset(); /* MISO floats high: all 0xFF, CRC never matches */
  foot_ads131m06_init(&adc, FOOT_SPI_ADC, FOOT_PIN_ADC_DRDY, FOOT_PIN_ADC_SYNC_RESET);
  for (int i = 0; i < 100; ++i) (void)foot_ads131m06_end(&adc, &sample);
  assert_false(foot_ads131m06_ok(&adc));
  assert_true(adc.counters.faults >= 1u);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_crc_matches_datasheet_variant),
      cmocka_unit_test(test_table_crc_equals_protocol_crc),
      cmocka_unit_test_setup(test_happy_path, setup),
      cmocka_unit_test_setup(test_background_read_path, setup),
      cmocka_unit_test_setup(test_wrong_id_then_recovery, setup),
      cmocka_unit_test_setup(test_missing_reset_ack, setup),
      cmocka_unit_test_setup(test_output_crc_error_drops_frame, setup),
      cmocka_unit_test_setup(test_persistent_crc_errors_reinit, setup),
      cmocka_unit_test_setup(test_input_crc_rejected_then_recovery, setup),
      cmocka_unit_test_setup(test_readback_mismatch_then_recovery, setup),
      cmocka_unit_test_setup(test_stuck_data_then_recovery, setup),
      cmocka_unit_test_setup(test_unexpected_device_reset_detected, setup),
      cmocka_unit_test_setup(test_drdy_loss_then_recovery, setup),
      cmocka_unit_test_setup(test_absent_device, setup),
  };
  return cmocka_run_group_tests_name("firmware_ads131m06", tests, NULL, NULL);
}
