/* The fuzz input of the frame targets: a sequence of CAN FD frames, each a record
 *
 *   byte 0     flags: bit 0 = protect the frame (rolling counter of its ID + E2E CRC), so the
 *              fuzzer reaches the layers behind the CRC check; clear = the bytes as given
 *   bytes 1-2  CAN ID, little-endian, masked to 11 bits
 *   byte 3     payload length (clamped to 64 and to the bytes left)
 *   then       the payload
 *
 * tests/fuzz/make_corpus.py writes the seeds in this format from the golden vectors. */
#ifndef SF_FUZZ_FRAMES_H
#define SF_FUZZ_FRAMES_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "sf/e2e.h"

#define SF_FUZZ_FLAG_PROTECT 0x01u
#define SF_FUZZ_RECORD_HEADER 4u

typedef struct {
  uint32_t id;
  uint8_t len;
  uint8_t data[64];
} sf_fuzz_frame_t;

typedef struct {
  const uint8_t *data;
  size_t size, pos;
  uint8_t counter[0x800]; /* next counter per ID for protected frames */
} sf_fuzz_reader_t;

static inline void sf_fuzz_reader_init(sf_fuzz_reader_t *r, const uint8_t *data, size_t size) {
  memset(r, 0, sizeof *r);
  r->data = data;
  r->size = size;
}

/* The next frame; 0 at the end of the input. */
static inline int sf_fuzz_next_frame(sf_fuzz_reader_t *r, sf_fuzz_frame_t *f) {
  if (r->size - r->pos < SF_FUZZ_RECORD_HEADER) {
    return 0;
  }
  const uint8_t *h = r->data + r->pos;
  r->pos += SF_FUZZ_RECORD_HEADER;
  f->id = (uint32_t)(h[1] | ((uint32_t)h[2] << 8)) & 0x7FFu;
  size_t len = h[3] > 64u ? 64u : h[3];
  if (len > r->size - r->pos) {
    len = r->size - r->pos;
  }
  memset(f->data, 0, sizeof f->data);
  memcpy(f->data, r->data + r->pos, len);
  r->pos += len;
  f->len = (uint8_t)len;
  if ((h[0] & SF_FUZZ_FLAG_PROTECT) != 0u && len >= SF_E2E_HEADER_BYTES) {
    sf_e2e_protect(f->id, f->data, len, r->counter[f->id]++);
  }
  return 1;
}

#endif /* SF_FUZZ_FRAMES_H */
