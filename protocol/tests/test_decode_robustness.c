/* Robustness of the frame decoder against arbitrary input: random IDs, lengths 0..64 and
 * single-byte mutations of valid frames. Built with AddressSanitizer and UBSan, so a read
 * past the received bytes or undefined behaviour fails the test. Each status seen is also
 * checked to be one of the documented ones. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "sf/frame.h"

static uint32_t rng_state = 0x12345678u;
static uint32_t next_random(void)
{
    rng_state ^= rng_state << 13; /* xorshift32: deterministic, seed fixed */
    rng_state ^= rng_state >> 17;
    rng_state ^= rng_state << 5;
    return rng_state;
}

static void decode_exact_heap_copy(uint32_t id, const uint8_t *bytes, size_t len, unsigned *seen)
{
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

static void random_frames_never_crash(void **state)
{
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

static void mutated_valid_frames_are_caught(void **state)
{
    (void)state;
    unsigned seen[SF_FRAME_ERR_RANGE + 1] = {0};
    double values[SF_MSG_MAX_SIGNALS] = {0};
    for (size_t m = 0; m < SF_MSG_COUNT; ++m) {
        const sf_msg_info_t *msg = &sf_msg_table[m];
        uint8_t frame[64];
        for (size_t s = 0; s < msg->signal_count; ++s) {
            values[s] = msg->signals[s].minimum > 0.0 ? msg->signals[s].minimum : 0.0;
        }
        assert_int_equal(sf_frame_encode(msg->frame_id, values, 3u, frame, sizeof frame),
                         msg->length);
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(random_frames_never_crash),
        cmocka_unit_test(mutated_valid_frames_are_caught),
    };
    return cmocka_run_group_tests_name("protocol_decode_robustness", tests, NULL, NULL);
}
