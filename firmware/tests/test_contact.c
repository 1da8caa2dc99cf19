/* Contact detection: force hysteresis, host hint combinations, hint timeout, no wrench. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "foot/contact.h"

static foot_contact c;

static int setup(void **state) {
  (void)state;
  foot_contact_init(&c, 40.0f, 20.0f);
  return 0;
}

static void test_hysteresis_without_hint(void **state) {
  (void)state;
  assert_int_equal(foot_contact_update(&c, 30.0f, true, 0), FOOT_CONTACT_SWING);
  assert_int_equal(foot_contact_update(&c, 41.0f, true, 0), FOOT_CONTACT_STANCE);
  assert_int_equal(foot_contact_update(&c, 25.0f, true, 0), FOOT_CONTACT_STANCE); /* held */
  assert_int_equal(foot_contact_update(&c, 19.0f, true, 0), FOOT_CONTACT_SWING);
  assert_int_equal(foot_contact_update(&c, 35.0f, true, 0), FOOT_CONTACT_SWING); /* held */
}

static void test_swing_hint_needs_on_threshold(void **state) {
  (void)state;
  foot_contact_set_hint(&c, FOOT_HINT_SWING, 0);
  assert_int_equal(foot_contact_update(&c, 45.0f, true, 1000), FOOT_CONTACT_STANCE); /* obstacle */
  assert_int_equal(foot_contact_update(&c, 30.0f, true, 2000), FOOT_CONTACT_SWING);  /* no latch */
}

static void test_stance_hint_lowers_the_bar(void **state) {
  (void)state;
  foot_contact_set_hint(&c, FOOT_HINT_STANCE, 0);
  assert_int_equal(foot_contact_update(&c, 25.0f, true, 1000), FOOT_CONTACT_STANCE);
  assert_int_equal(foot_contact_update(&c, 10.0f, true, 2000), FOOT_CONTACT_SWING); /* late touchdown */
}

static void test_hint_times_out(void **state) {
  (void)state;
  foot_contact_set_hint(&c, FOOT_HINT_STANCE, 0);
  assert_int_equal(foot_contact_active_hint(&c, 100000), FOOT_HINT_STANCE);
  assert_int_equal(foot_contact_active_hint(&c, 100001), FOOT_HINT_NONE);
  assert_int_equal(foot_contact_update(&c, 25.0f, true, 200000), FOOT_CONTACT_SWING);
}

static void test_no_wrench_uses_hint_or_unknown(void **state) {
  (void)state;
  assert_int_equal(foot_contact_update(&c, 500.0f, false, 0), FOOT_CONTACT_UNKNOWN);
  foot_contact_set_hint(&c, FOOT_HINT_STANCE, 0);
  assert_int_equal(foot_contact_update(&c, 0.0f, false, 10), FOOT_CONTACT_STANCE);
  foot_contact_set_hint(&c, FOOT_HINT_SWING, 20);
  assert_int_equal(foot_contact_update(&c, 0.0f, false, 30), FOOT_CONTACT_SWING);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_hysteresis_without_hint, setup),
      cmocka_unit_test_setup(test_swing_hint_needs_on_threshold, setup),
      cmocka_unit_test_setup(test_stance_hint_lowers_the_bar, setup),
      cmocka_unit_test_setup(test_hint_times_out, setup),
      cmocka_unit_test_setup(test_no_wrench_uses_hint_or_unknown, setup),
  };
  return cmocka_run_group_tests_name("firmware_contact", tests, NULL, NULL);
}
