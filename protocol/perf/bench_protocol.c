/* Benchmark: cost of the host-side frame path (decode + E2E + range check) and of the
 * foot-side encode of a 48-byte FootState frame. Prints JSON lines (tools/bench.py). */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under -std=c11 */
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "sf/frame.h"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(void) {
  enum { FRAMES = 200000 };
  const sf_msg_info_t *msg = sf_msg_find(0x021u);
  double values[SF_MSG_MAX_SIGNALS] = {0};
  values[3] = 1.0; /* SoleQuat_W */
  uint8_t frame[64];
  volatile double sink = 0.0;

  double t0 = now_s();
  for (int i = 0; i < FRAMES; ++i) {
    values[20] = (double)(i % 100); /* Force_Z changes so nothing is hoisted */
    sink += sf_frame_encode(msg->frame_id, values, (uint8_t)i, frame, sizeof frame);
  }
  const double encode_ns = 1e9 * (now_s() - t0) / FRAMES;

  sf_frame_rx_t rx;
  memset(&rx, 0, sizeof rx);
  t0 = now_s();
  for (int i = 0; i < FRAMES; ++i) {
    frame[0] = (uint8_t)i;
    sf_e2e_protect(msg->frame_id, frame, msg->length, (uint8_t)i);
    double out[SF_MSG_MAX_SIGNALS];
    sink += (double)sf_frame_decode(&rx, msg->frame_id, frame, msg->length, NULL, out, NULL);
  }
  const double decode_ns = 1e9 * (now_s() - t0) / FRAMES;
  (void)sink;
  printf("{\"name\": \"protocol.foot_state_encode_ns\", \"value\": %.1f, \"unit\": \"ns\"}\n", encode_ns);
  printf("{\"name\": \"protocol.foot_state_protect_decode_ns\", \"value\": %.1f, \"unit\": \"ns\"}\n", decode_ns);
  /* 1600 FootState frames/s arrive at the host: the share of one core they cost */
  printf("{\"name\": \"protocol.host_decode_core_share\", \"value\": %.6f, \"unit\": \"fraction\"}\n",
         1600.0 * decode_ns * 1e-9);
  return 0;
}
