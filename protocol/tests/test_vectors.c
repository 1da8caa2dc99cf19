/* Golden vectors, C side: every case of protocol/vectors/vectors.json decodes to the same
 * status and physical values, and re-encodes to the same bytes (CRC and counter included). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "sf/frame.h"
#include "vectors.h"

static int signal_index(const sf_msg_info_t *msg, const char *name) {
  for (int i = 0; i < msg->signal_count; ++i) {
    if (strcmp(msg->signals[i].name, name) == 0) {
      return i;
    }
  }
  return -1;
}

static void check_case(void **state) {
  const vec_case_t *vc = (const vec_case_t *)*state;
  sf_frame_rx_t rx;
  memset(&rx, 0, sizeof rx);
  for (size_t f = 0; f < vc->frame_count; ++f) {
    const vec_frame_t *fr = &vc->frames[f];
    const sf_msg_info_t *msg = NULL;
    double values[SF_MSG_MAX_SIGNALS];
    const sf_frame_status_t status = sf_frame_decode(&rx, fr->id, fr->data, fr->len, &msg, values, NULL);
    assert_string_equal(sf_frame_status_name(status), fr->expect);
    if (status != SF_FRAME_OK) {
      continue;
    }
    assert_int_equal(fr->value_count, msg->signal_count);
    for (size_t v = 0; v < fr->value_count; ++v) {
      const int idx = signal_index(msg, fr->values[v].signal);
      assert_true(idx >= 0);
      const double want = fr->values[v].value;
      assert_true(fabs(values[idx] - want) <= 1e-9 * fmax(1.0, fabs(want)));
    }
    uint8_t out[64];
    const int len = sf_frame_encode(fr->id, values, (uint8_t)values[0], out, sizeof out);
    assert_int_equal(len, fr->len);
    assert_memory_equal(out, fr->data, fr->len);
  }
}

int main(void) {
  static struct CMUnitTest tests[VEC_CASE_COUNT];
  for (size_t i = 0; i < VEC_CASE_COUNT; ++i) {
    tests[i] = (struct CMUnitTest){vec_cases[i].name, check_case, NULL, NULL, (void *)&vec_cases[i]};
  }
  return _cmocka_run_group_tests("protocol_vectors_c", tests, VEC_CASE_COUNT, NULL, NULL);
}
