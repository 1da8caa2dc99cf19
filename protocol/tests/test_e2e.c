/* E2E counter and CRC helpers (protocol/c/e2e.c). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "sf/e2e.h"
#include "sf/frame.h"

static void crc16_check_value(void **state) {
  (void)state;
  const uint8_t check[] = "123456789"; /* the catalogue check input of CRC-16/CCITT-FALSE */
  assert_int_equal(sf_crc16_ccitt(0xFFFFu, check, 9u), 0x29B1u);
}

static void protect_then_check_accepts(void **state) {
  (void)state;
  uint8_t frame[16] = {0};
  for (size_t i = 3; i < sizeof frame; ++i) {
    frame[i] = (uint8_t)(i * 7u);
  }
  sf_e2e_rx_t rx = {0};
  sf_e2e_protect(0x021u, frame, sizeof frame, 200u);
  assert_int_equal(sf_e2e_check(&rx, 0x021u, frame, sizeof frame), SF_E2E_OK);
  assert_int_equal(frame[0], 200u);
}

static void every_single_bit_flip_is_caught(void **state) {
  (void)state;
  uint8_t frame[48];
  for (size_t i = 0; i < sizeof frame; ++i) {
    frame[i] = (uint8_t)(0xA5u ^ i);
  }
  sf_e2e_protect(0x062u, frame, sizeof frame, 9u);
  for (size_t bit = 0; bit < 8u * sizeof frame; ++bit) {
    uint8_t copy[48];
    memcpy(copy, frame, sizeof copy);
    copy[bit / 8u] ^= (uint8_t)(1u << (bit % 8u));
    sf_e2e_rx_t rx = {0};
    assert_int_equal(sf_e2e_check(&rx, 0x062u, copy, sizeof copy), SF_E2E_ERR_CRC);
  }
}

static void counter_wraps_and_counts_losses(void **state) {
  (void)state;
  uint8_t frame[8] = {0};
  sf_e2e_rx_t rx = {0};
  const uint8_t counters[] = {254u, 255u, 0u, 3u};
  for (size_t i = 0; i < sizeof counters; ++i) {
    sf_e2e_protect(0x03Fu, frame, sizeof frame, counters[i]);
    assert_int_equal(sf_e2e_check(&rx, 0x03Fu, frame, sizeof frame), SF_E2E_OK);
  }
  assert_int_equal(rx.lost_frames, 2u);
}

static void repeated_and_jump_are_distinct_and_resync(void **state) {
  (void)state;
  uint8_t frame[8] = {0};
  sf_e2e_rx_t rx = {0};
  sf_e2e_protect(0x03Fu, frame, sizeof frame, 7u);
  assert_int_equal(sf_e2e_check(&rx, 0x03Fu, frame, sizeof frame), SF_E2E_OK);
  assert_int_equal(sf_e2e_check(&rx, 0x03Fu, frame, sizeof frame), SF_E2E_ERR_REPEATED);
  sf_e2e_protect(0x03Fu, frame, sizeof frame, 7u + SF_E2E_MAX_COUNTER_STEP + 1u);
  assert_int_equal(sf_e2e_check(&rx, 0x03Fu, frame, sizeof frame), SF_E2E_ERR_COUNTER_JUMP);
  sf_e2e_protect(0x03Fu, frame, sizeof frame, 7u + SF_E2E_MAX_COUNTER_STEP + 2u);
  assert_int_equal(sf_e2e_check(&rx, 0x03Fu, frame, sizeof frame), SF_E2E_OK);
}

static void short_frame_is_rejected_without_reading(void **state) {
  (void)state;
  const uint8_t two[2] = {1u, 2u};
  sf_e2e_rx_t rx = {0};
  assert_int_equal(sf_e2e_check(&rx, 0x021u, two, sizeof two), SF_E2E_ERR_SHORT);
  double values[SF_MSG_MAX_SIGNALS];
  assert_int_equal(sf_frame_decode(NULL, 0x021u, two, sizeof two, NULL, values, NULL), SF_FRAME_ERR_LENGTH);
  assert_int_equal(sf_frame_decode(NULL, 0x7FFu, two, sizeof two, NULL, values, NULL), SF_FRAME_ERR_UNKNOWN_ID);
}

static void message_table_is_sorted_and_complete(void **state) {
  (void)state;
  for (size_t i = 1; i < SF_MSG_COUNT; ++i) {
    assert_true(sf_msg_table[i - 1].frame_id < sf_msg_table[i].frame_id);
  }
  for (size_t i = 0; i < SF_MSG_COUNT; ++i) {
    assert_ptr_equal(sf_msg_find(sf_msg_table[i].frame_id), &sf_msg_table[i]);
    assert_string_equal(sf_msg_table[i].signals[0].name, "E2eCounter");
    assert_string_equal(sf_msg_table[i].signals[1].name, "E2eCrc");
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(crc16_check_value),
      cmocka_unit_test(protect_then_check_accepts),
      cmocka_unit_test(every_single_bit_flip_is_caught),
      cmocka_unit_test(counter_wraps_and_counts_losses),
      cmocka_unit_test(repeated_and_jump_are_distinct_and_resync),
      cmocka_unit_test(short_frame_is_rejected_without_reading),
      cmocka_unit_test(message_table_is_sorted_and_complete),
  };
  return cmocka_run_group_tests_name("protocol_e2e", tests, NULL, NULL);
}
