/* Robustness of the frame decoder against arbitrary input: random IDs, lengths 0..64 and
 * single-byte mutations of valid frames. Built with AddressSanitizer and UBSan, so a read
 * past the received bytes or undefined behaviour fails the test. Each status seen is also
 * checked to be one of the documented ones; the encoder saturates any double at the signal's
 * raw limits without undefined behaviour. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "sf/frame.h"

static uint32_t rng_state = 0x12345678u;
static uint32_t next_random(void) {
  rng_state ^= rng_state << 13; /* xorshift32: deterministic, seed fixed */
  rng_state ^= rng_state >> 17;
  rng_state ^= rng_state << 5;
  return rng_state;
}

static void decode_exact_heap_copy(uint32_t id, const uint8_t *bytes, size_t len, unsigned *seen) {
  /* an exact-size heap copy, so ASan flags a read of even one byte beyond len */
  uint8_t *copy = malloc(len == 0 ? 1 : len);
  assert_non_null(copy);
  memcpy(copy, bytes, len);
  double values[SF_MSG_MAX_SIGNALS];
  const sf_frame_status_t st = sf_frame_decode(NULL, id, copy, len, NULL, values, NULL);
  assert_true(st <= SF_FRAME_ERR_RANGE);
  seen[st]++;
  free(copy);
}

static void random_frames_never_crash(void **state) {
  (void)state;
  unsigned seen[SF_FRAME_ERR_RANGE + 1] = {0};
  uint8_t bytes[64];
  for (int i = 0; i < 20000; ++i) {
    const uint32_t id = next_random() & 0x7FFu;
    const size_t len = next_random() % 65u;
    for (size_t b = 0; b < len; ++b) {
      bytes[b] = (uint8_t)next_random();
    }
    decode_exact_heap_copy(id, bytes, len, seen);
  }
  assert_true(seen[SF_FRAME_ERR_UNKNOWN_ID] > 0);
  assert_true(seen[SF_FRAME_ERR_LENGTH] > 0);
}

static void mutated_valid_frames_are_caught(void **state) {
  (void)state;
  unsigned seen[SF_FRAME_ERR_RANGE + 1] = {0};
  double values[SF_MSG_MAX_SIGNALS] = {0};
  for (size_t m = 0; m < SF_MSG_COUNT; ++m) {
    const sf_msg_info_t *msg = &sf_msg_table[m];
    uint8_t frame[64];
    for (size_t s = 0; s < msg->signal_count; ++s) {
      values[s] = msg->signals[s].minimum > 0.0 ? msg->signals[s].minimum : 0.0;
    }
    assert_int_equal(sf_frame_encode(msg->frame_id, values, 3u, frame, sizeof frame), msg->length);
    decode_exact_heap_copy(msg->frame_id, frame, msg->length, seen);
    for (int k = 0; k < 50; ++k) {
      uint8_t mutated[64];
      memcpy(mutated, frame, msg->length);
      mutated[next_random() % msg->length] ^= (uint8_t)(1u + next_random() % 255u);
      unsigned before = seen[SF_FRAME_OK];
      decode_exact_heap_copy(msg->frame_id, mutated, msg->length, seen);
      assert_int_equal(seen[SF_FRAME_OK], before); /* the CRC catches every 1-byte change */
    }
    decode_exact_heap_copy(msg->frame_id, frame, msg->length - 1u, seen);
  }
  assert_int_equal(seen[SF_FRAME_OK], SF_MSG_COUNT);
  assert_true(seen[SF_FRAME_ERR_CRC] >= 50u * SF_MSG_COUNT);
}

/* The physical value of a signal's largest (high) or smallest raw value. */
static double raw_limit_value(const sf_signal_info_t *s, int high) {
  double raw;
  if (s->is_signed) {
    raw = high ? ldexp(1.0, s->bits - 1) - 1.0 : -ldexp(1.0, s->bits - 1);
  } else {
    raw = high ? ldexp(1.0, s->bits) - 1.0 : 0.0;
  }
  return raw * s->scale + s->offset;
}

/* Regression (fuzzing, issue 18): a LockstepSync with SimTime_us >= 2^63 passed decode and
 * its re-encode converted the value through int64_t, which is undefined (UBSan: "outside the
 * range of representable values"). The all-ones time must decode and re-encode unchanged. */
static void lockstep_sync_max_sim_time_round_trips(void **state) {
  (void)state;
  const sf_msg_info_t *msg = sf_msg_find(0x200u);
  assert_non_null(msg);
  for (int pattern = 0; pattern < 2; ++pattern) {
    uint8_t frame[64] = {0};
    for (size_t b = 7; b < 15; ++b) {
      frame[b] = 0xFFu; /* SimTime_us: bits 56..119 */
    }
    if (pattern == 1) {
      memset(frame + 7, 0, 7);
      frame[14] = 0x80u; /* exactly 2^63 */
    }
    sf_e2e_protect(msg->frame_id, frame, msg->length, 9u);
    double values[SF_MSG_MAX_SIGNALS];
    assert_int_equal(sf_frame_decode(NULL, msg->frame_id, frame, msg->length, NULL, values, NULL), SF_FRAME_OK);
    assert_true(values[3] >= ldexp(1.0, 63));
    uint8_t again[64];
    assert_int_equal(sf_frame_encode(msg->frame_id, values, 9u, again, sizeof again), msg->length);
    assert_memory_equal(again, frame, msg->length);
  }
}

/* Every integer signal of every message, encoded from +-1e300, +-inf and NaN: the frame
 * carries the signal's raw limits (0 for NaN), never a wrapped value. */
static void out_of_range_values_saturate(void **state) {
  (void)state;
  const double inputs[5] = {1e300, INFINITY, -1e300, -INFINITY, NAN};
  size_t checked = 0;
  for (size_t m = 0; m < SF_MSG_COUNT; ++m) {
    const sf_msg_info_t *msg = &sf_msg_table[m];
    for (size_t s = 2; s < msg->signal_count; ++s) {
      const sf_signal_info_t *sig = &msg->signals[s];
      if (sig->is_float) {
        continue;
      }
      for (size_t k = 0; k < 5; ++k) {
        double values[SF_MSG_MAX_SIGNALS] = {0};
        values[s] = inputs[k];
        uint8_t frame[64];
        assert_int_equal(sf_frame_encode(msg->frame_id, values, 1u, frame, sizeof frame), msg->length);
        double out[SF_MSG_MAX_SIGNALS];
        (void)sf_frame_decode(NULL, msg->frame_id, frame, msg->length, NULL, out, NULL);
        const double want = k == 4 ? sig->offset : raw_limit_value(sig, k < 2);
        if (fabs(out[s] - want) > 1e-9 * fmax(1.0, fabs(want))) {
          fail_msg("%s.%s from %g: decoded %.17g, want %.17g", msg->name, sig->name, inputs[k], out[s], want);
        }
        ++checked;
      }
    }
  }
  assert_true(checked > 5u * SF_MSG_COUNT);
}

/* Regression (fuzzing, issue 18): the encoder rounded with floor(x + 0.5), and for a raw value
 * x >= 2^52 that addition rounds to even first, so an odd 64-bit word (FwUpdateData) decoded
 * and re-encoded one too large. Every raw value from 2^52 to 2^53 + some must survive. */
static void large_raw_values_round_trip_exactly(void **state) {
  (void)state;
  const sf_msg_info_t *msg = sf_msg_find(0x0B2u); /* FwUpdateData_RF: Data0..Data5, u64 */
  assert_non_null(msg);
  const uint64_t raws[4] = {8447616563085457ull, (1ull << 52) + 1u, (1ull << 53) - 1u, (1ull << 52) + 3u};
  for (size_t k = 0; k < 4; ++k) {
    double values[SF_MSG_MAX_SIGNALS] = {0};
    for (size_t s = 4; s < msg->signal_count; ++s) {
      values[s] = (double)raws[k]; /* exact: below 2^53 */
    }
    uint8_t frame[64];
    assert_int_equal(sf_frame_encode(msg->frame_id, values, 1u, frame, sizeof frame), msg->length);
    double out[SF_MSG_MAX_SIGNALS];
    assert_int_equal(sf_frame_decode(NULL, msg->frame_id, frame, msg->length, NULL, out, NULL), SF_FRAME_OK);
    for (size_t s = 4; s < msg->signal_count; ++s) {
      if (out[s] != values[s]) {
        fail_msg("%s: raw %llu came back as %.17g", msg->signals[s].name, (unsigned long long)raws[k], out[s]);
      }
    }
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(random_frames_never_crash),
      cmocka_unit_test(mutated_valid_frames_are_caught),
      cmocka_unit_test(lockstep_sync_max_sim_time_round_trips),
      cmocka_unit_test(out_of_range_values_saturate),
      cmocka_unit_test(large_raw_values_round_trip_exactly),
  };
  return cmocka_run_group_tests_name("protocol_decode_robustness", tests, NULL, NULL);
}
