/* libFuzzer target: the C protocol decoder (sf_frame_decode over the generated codecs) and
 * the E2E check, on any sequence of frames (format: fuzz_frames.h). Beyond "no crash, no
 * sanitizer finding, no read past the received length" (every frame is decoded from an
 * exact-size heap copy), it asserts:
 *   - every status is a documented one, a range error names a non-E2E signal;
 *   - the E2E check counts at most SF_E2E_MAX_COUNTER_STEP - 1 lost frames per frame;
 *   - an accepted frame re-encodes to its length, and that frame decodes to the same values
 *     (encoder and decoder agree on every value the decoder accepts). */
#include <stdlib.h>
#include <string.h>

#include "fuzz_check.h"
#include "fuzz_frames.h"
#include "sf/frame.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_round_trip(const sf_fuzz_frame_t *f, const sf_msg_info_t *msg, const double *values) {
  uint8_t again[64];
  const int len = sf_frame_encode(f->id, values, f->data[0], again, sizeof again);
  SF_FUZZ_REQUIRE(len == (int)f->len, "0x%03X re-encoded to %d bytes, not %u", (unsigned)f->id, len, (unsigned)f->len);
  double round[SF_MSG_MAX_SIGNALS];
  const sf_frame_status_t st = sf_frame_decode(NULL, f->id, again, (size_t)len, NULL, round, NULL);
  SF_FUZZ_REQUIRE(st == SF_FRAME_OK, "0x%03X re-encoded frame decodes as %s", (unsigned)f->id,
                  sf_frame_status_name(st));
  for (size_t i = SF_E2E_HEADER_BYTES - 1u; i < msg->signal_count; ++i) {
    SF_FUZZ_REQUIRE(memcmp(&round[i], &values[i], sizeof(double)) == 0, "%s.%s: %.17g re-encodes to %.17g", msg->name,
                    msg->signals[i].name, values[i], round[i]);
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static sf_fuzz_reader_t reader;
  sf_fuzz_reader_init(&reader, data, size);
  sf_frame_rx_t rx;
  memset(&rx, 0, sizeof rx);
  sf_e2e_rx_t e2e;
  memset(&e2e, 0, sizeof e2e);
  sf_fuzz_frame_t f;
  while (sf_fuzz_next_frame(&reader, &f)) {
    uint8_t *copy = malloc(f.len == 0u ? 1u : f.len);
    SF_FUZZ_REQUIRE(copy != NULL, "out of memory");
    memcpy(copy, f.data, f.len);

    const uint32_t lost_before = e2e.lost_frames;
    const sf_e2e_status_t es = sf_e2e_check(&e2e, f.id, copy, f.len);
    SF_FUZZ_REQUIRE(es <= SF_E2E_ERR_COUNTER_JUMP, "E2E status %d", (int)es);
    SF_FUZZ_REQUIRE(e2e.lost_frames - lost_before <= SF_E2E_MAX_COUNTER_STEP - 1u, "E2E counted %u lost frames at once",
                    (unsigned)(e2e.lost_frames - lost_before));

    const sf_msg_info_t *msg = NULL;
    double values[SF_MSG_MAX_SIGNALS];
    size_t bad = SIZE_MAX;
    const sf_frame_status_t st = sf_frame_decode(&rx, f.id, copy, f.len, &msg, values, &bad);
    SF_FUZZ_REQUIRE(st <= SF_FRAME_ERR_RANGE, "frame status %d", (int)st);
    SF_FUZZ_REQUIRE((st == SF_FRAME_ERR_UNKNOWN_ID) == (msg == NULL), "info vs status %s", sf_frame_status_name(st));
    if (st == SF_FRAME_ERR_RANGE) {
      SF_FUZZ_REQUIRE(bad >= 2u && bad < msg->signal_count, "range error at signal %zu", bad);
    }
    if (st == SF_FRAME_OK) {
      check_round_trip(&f, msg, values);
    }
    free(copy);
  }
  return 0;
}
