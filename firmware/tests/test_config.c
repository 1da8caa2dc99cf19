/* Config pages: round trip through flash, every way a page can be bad falls back to the
 * defaults with a status naming the reason, and the A/B pair: boot from the newer valid
 * page, a save writes the other one, a failed or interrupted save keeps the previous
 * config. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "foot/config.h"
#include "foot/crc32.h"
#include "foot/le.h"
#include "foot_native.h"
#include "test_helpers.h"

static foot_config sample_config(void) {
  foot_config c;
  foot_config_defaults(&c);
  c.node_id = 3;
  for (int i = 0; i < 36; ++i) c.cal[i] = (float)(i - 17) * 1.5f;
  for (int i = 0; i < 6; ++i) c.bridge_offset[i] = 0.01f * (float)(i + 1);
  c.contact_on_n = 55.0f;
  c.contact_off_n = 25.0f;
  return c;
}

static int setup(void **state) {
  (void)state;
  foot_native_reset();
  return 0;
}

static void test_crc32_check_value(void **state) {
  (void)state;
  const uint8_t text[] = "123456789";
  assert_int_equal(foot_crc32(text, 9), 0xCBF43926u);
  uint32_t s = foot_crc32_update(FOOT_CRC32_INIT, text, 4);
  assert_int_equal(foot_crc32_final(foot_crc32_update(s, text + 4, 5)), 0xCBF43926u);
}

static void test_layout_matches_board_md(void **state) {
  (void)state;
  foot_config c = sample_config();
  uint8_t page[FOOT_CONFIG_PAGE_BYTES];
  foot_config_serialize_seq(&c, 0u, page);
  assert_memory_equal(page, "FSCF", 4);
  assert_int_equal(foot_le16(page + 4), 1);
  assert_int_equal(foot_le16(page + 6), 180);
  assert_int_equal(page[8], 3);
  assert_near(foot_le_f32(page + 8 + 4), c.cal[0], 0);
  assert_near(foot_le_f32(page + 8 + 148 + 20), c.bridge_offset[5], 0);
  assert_near(foot_le_f32(page + 8 + 172), 55.0, 0);
  assert_near(foot_le_f32(page + 8 + 176), 25.0, 0);
  assert_int_equal(foot_le32(page + 188), foot_crc32(page, 188));
}

static void test_round_trip_through_flash(void **state) {
  (void)state;
  foot_config c = sample_config(), back;
  assert_int_equal(foot_config_save_pair(&c, NULL), FOOT_HAL_OK);
  assert_int_equal(foot_config_load_pair(&back, NULL), FOOT_CONFIG_OK);
  assert_memory_equal(&c, &back, sizeof c);
  /* A second save over a programmed page works (the page is erased first). */
  c.node_id = 4;
  assert_int_equal(foot_config_save_pair(&c, NULL), FOOT_HAL_OK);
  assert_int_equal(foot_config_load_pair(&back, NULL), FOOT_CONFIG_OK);
  assert_int_equal(back.node_id, 4);
}

static void expect_fallback(foot_config_status expected) {
  foot_config got, defaults;
  foot_config_defaults(&defaults);
  assert_int_equal(foot_config_load_pair(&got, NULL), expected);
  assert_memory_equal(&got, &defaults, sizeof got);
  assert_int_equal(got.node_id, 1);
}

static void corrupt(size_t offset, uint8_t value, bool fix_crc) {
  foot_config c = sample_config();
  uint8_t page[FOOT_CONFIG_PAGE_BYTES];
  foot_config_serialize_seq(&c, 0u, page);
  page[offset] = value;
  if (fix_crc) foot_put_le32(page + 188, foot_crc32(page, 188));
  memcpy(foot_native_flash(FOOT_CONFIG_ADDR), page, sizeof page);
}

static void test_erased_page_falls_back(void **state) {
  (void)state;
  expect_fallback(FOOT_CONFIG_ERASED);
}

static void test_bad_crc_falls_back(void **state) {
  (void)state;
  corrupt(8 + 10, 0x5A, false);
  expect_fallback(FOOT_CONFIG_BAD_CRC);
}

static void test_bad_magic_version_length(void **state) {
  (void)state;
  corrupt(0, 'X', true);
  expect_fallback(FOOT_CONFIG_BAD_MAGIC);
  corrupt(4, 2, true);
  expect_fallback(FOOT_CONFIG_BAD_VERSION);
  corrupt(6, 100, true);
  expect_fallback(FOOT_CONFIG_BAD_LENGTH);
}

static void test_implausible_values_fall_back(void **state) {
  (void)state;
  corrupt(8, 7, true); /* node 7 does not exist */
  expect_fallback(FOOT_CONFIG_BAD_VALUE);
  foot_config c = sample_config();
  c.contact_off_n = 80.0f; /* off above on: no hysteresis */
  uint8_t page[FOOT_CONFIG_PAGE_BYTES];
  foot_config_serialize_seq(&c, 0u, page);
  memcpy(foot_native_flash(FOOT_CONFIG_ADDR), page, sizeof page);
  expect_fallback(FOOT_CONFIG_BAD_VALUE);
  assert_int_equal(foot_config_save_pair(&c, NULL), FOOT_HAL_BAD_ARG); /* never written */
}

static void test_flash_error_reported(void **state) {
  (void)state;
  foot_config c = sample_config();
  foot_native_flash_fail_next();
  assert_int_equal(foot_config_save_pair(&c, NULL), FOOT_HAL_HW_ERROR);
}

static void write_page(uint32_t addr, const foot_config *c, uint16_t sequence) {
  uint8_t page[FOOT_CONFIG_PAGE_BYTES];
  foot_config_serialize_seq(c, sequence, page);
  memcpy(foot_native_flash(addr), page, sizeof page);
}

static void test_boots_from_the_newer_page(void **state) {
  (void)state;
  foot_config a = sample_config(), b = sample_config(), got;
  b.node_id = 2;
  foot_config_page page;
  write_page(FOOT_CONFIG_ADDR, &a, 7);
  write_page(FOOT_CONFIG_B_ADDR, &b, 8);
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_OK);
  assert_int_equal(page, FOOT_CONFIG_PAGE_B);
  assert_int_equal(got.node_id, 2);
  write_page(FOOT_CONFIG_ADDR, &a, 8); /* a tie: A */
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_OK);
  assert_int_equal(page, FOOT_CONFIG_PAGE_A);
  write_page(FOOT_CONFIG_ADDR, &a, 0xFFFFu);
  write_page(FOOT_CONFIG_B_ADDR, &b, 0u); /* B wrapped past A: still the newer */
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_OK);
  assert_int_equal(page, FOOT_CONFIG_PAGE_B);
  assert_int_equal(foot_config_sequence(foot_native_flash(FOOT_CONFIG_B_ADDR)), 0);
}

static void test_bad_page_a_falls_back_to_b(void **state) {
  (void)state;
  foot_config b = sample_config(), got;
  b.node_id = 4;
  foot_config_page page;
  write_page(FOOT_CONFIG_B_ADDR, &b, 1);
  corrupt(8 + 40, 0x77, false); /* A newer by nothing, and its CRC is bad */
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_OK);
  assert_int_equal(page, FOOT_CONFIG_PAGE_B);
  assert_memory_equal(&got, &b, sizeof got);
  /* Both bad: defaults, the reason of page A, no page in use. */
  foot_native_flash(FOOT_CONFIG_B_ADDR)[8] = 9;
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_BAD_CRC);
  assert_int_equal(page, FOOT_CONFIG_PAGE_NONE);
  assert_int_equal(got.node_id, 1);
}

static void test_save_writes_the_other_page(void **state) {
  (void)state;
  foot_config c = sample_config(), got;
  foot_config_page written = FOOT_CONFIG_PAGE_NONE, page;
  assert_int_equal(foot_config_save_pair(&c, &written), FOOT_HAL_OK); /* both erased: A */
  assert_int_equal(written, FOOT_CONFIG_PAGE_A);
  c.node_id = 2;
  assert_int_equal(foot_config_save_pair(&c, &written), FOOT_HAL_OK);
  assert_int_equal(written, FOOT_CONFIG_PAGE_B);
  assert_int_equal(foot_config_sequence(foot_native_flash(FOOT_CONFIG_B_ADDR)), 1);
  assert_int_equal(foot_native_flash(FOOT_CONFIG_ADDR)[8], 3); /* the previous config, kept */
  c.node_id = 4;
  assert_int_equal(foot_config_save_pair(&c, &written), FOOT_HAL_OK);
  assert_int_equal(written, FOOT_CONFIG_PAGE_A);
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_OK);
  assert_int_equal(page, FOOT_CONFIG_PAGE_A);
  assert_int_equal(got.node_id, 4);
  assert_int_equal(foot_config_sequence(foot_native_flash(FOOT_CONFIG_ADDR)), 2);
}

static void test_failed_or_interrupted_save_keeps_the_previous_config(void **state) {
  (void)state;
  foot_config c = sample_config(), got;
  foot_config_page written = FOOT_CONFIG_PAGE_NONE, page;
  assert_int_equal(foot_config_save_pair(&c, &written), FOOT_HAL_OK); /* node 3 in A */
  foot_config next = c;
  next.node_id = 1;
  next.cal[0] = 99.0f;
  /* The erase of B fails: nothing of A is touched, the foot still boots as node 3. */
  foot_native_flash_fail_next();
  assert_int_equal(foot_config_save_pair(&next, &written), FOOT_HAL_HW_ERROR);
  assert_int_equal(written, FOOT_CONFIG_PAGE_A);
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_OK);
  assert_memory_equal(&got, &c, sizeof got);
  /* Power lost half-way through programming B: B is half written (here: its first 96
   * bytes, the rest erased). The foot boots from A. */
  uint8_t half[FOOT_CONFIG_PAGE_BYTES];
  foot_config_serialize_seq(&next, 1, half);
  memset(foot_native_flash(FOOT_CONFIG_B_ADDR), 0xFF, FOOT_FLASH_PAGE_BYTES);
  memcpy(foot_native_flash(FOOT_CONFIG_B_ADDR), half, 96);
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_OK);
  assert_int_equal(page, FOOT_CONFIG_PAGE_A);
  assert_memory_equal(&got, &c, sizeof got);
  /* The next save writes B again (A stays in use until B verified). */
  assert_int_equal(foot_config_save_pair(&next, &written), FOOT_HAL_OK);
  assert_int_equal(written, FOOT_CONFIG_PAGE_B);
  assert_int_equal(foot_config_load_pair(&got, &page), FOOT_CONFIG_OK);
  assert_memory_equal(&got, &next, sizeof got);
  assert_int_equal(foot_native_flash(FOOT_CONFIG_ADDR)[8], 3);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_crc32_check_value),
      cmocka_unit_test(test_layout_matches_board_md),
      cmocka_unit_test_setup(test_round_trip_through_flash, setup),
      cmocka_unit_test_setup(test_erased_page_falls_back, setup),
      cmocka_unit_test_setup(test_bad_crc_falls_back, setup),
      cmocka_unit_test_setup(test_bad_magic_version_length, setup),
      cmocka_unit_test_setup(test_implausible_values_fall_back, setup),
      cmocka_unit_test_setup(test_flash_error_reported, setup),
      cmocka_unit_test_setup(test_boots_from_the_newer_page, setup),
      cmocka_unit_test_setup(test_bad_page_a_falls_back_to_b, setup),
      cmocka_unit_test_setup(test_save_writes_the_other_page, setup),
      cmocka_unit_test_setup(test_failed_or_interrupted_save_keeps_the_previous_config, setup),
  };
  return cmocka_run_group_tests_name("firmware_config", tests, NULL, NULL);
}
