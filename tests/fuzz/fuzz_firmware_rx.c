/* libFuzzer target: the foot firmware's receive path, on the native port. Each input boots
 * a foot (node LF, valid config page, no sensors attached: the sensor paths report faults)
 * and feeds it the input's frames (format: fuzz_frames.h) through the CAN acceptance filter,
 * three per 1 ms tick as the RX FIFO holds, through foot_app_tick: E2E check, unpack, range
 * checks, commands, parameter service, firmware update. Beyond "no crash, no sanitizer
 * finding" it asserts that every frame the foot sends in return is one the host's decoder
 * accepts (length, CRC, counter, every value in its DBC range), whatever it was sent. */
#include <string.h>

#include "foot/app.h"
#include "foot/config.h"
#include "foot_native.h"
#include "fuzz_check.h"
#include "fuzz_frames.h"
#include "sf/frame.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define FRAMES_PER_TICK 3u
#define TRAILING_TICKS 3u

static foot_app app;
static sf_frame_rx_t host_rx;
static sf_fuzz_reader_t reader;

static void run_tick(void) {
  foot_app_tick(&app, foot_hal_wait_tick());
  foot_can_frame out;
  while (foot_native_can_pop_tx(&out)) {
    const sf_msg_info_t *msg = NULL;
    double values[SF_MSG_MAX_SIGNALS];
    size_t bad = 0;
    const sf_frame_status_t st = sf_frame_decode(&host_rx, out.id, out.data, out.len, &msg, values, &bad);
    SF_FUZZ_REQUIRE(st == SF_FRAME_OK, "the foot sent 0x%03X, which the host rejects: %s%s%s", (unsigned)out.id,
                    sf_frame_status_name(st), st == SF_FRAME_ERR_RANGE ? " at " : "",
                    st == SF_FRAME_ERR_RANGE ? msg->signals[bad].name : "");
  }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  foot_native_reset();
  foot_config cfg;
  foot_config_defaults(&cfg);
  cfg.node_id = 1u;
  SF_FUZZ_REQUIRE(foot_config_save_pair(&cfg, NULL) == FOOT_HAL_OK, "config page write");
  memset(&app, 0, sizeof app);
  foot_app_init(&app);
  memset(&host_rx, 0, sizeof host_rx);

  sf_fuzz_reader_init(&reader, data, size);
  sf_fuzz_frame_t f;
  unsigned queued = 0;
  while (sf_fuzz_next_frame(&reader, &f)) {
    foot_can_frame frame = {f.id, f.len, {0}};
    memcpy(frame.data, f.data, f.len);
    (void)foot_native_can_push_rx(&frame); /* the filter drops other nodes' frames */
    if (++queued == FRAMES_PER_TICK) {
      run_tick();
      queued = 0;
    }
  }
  for (unsigned i = 0; i < TRAILING_TICKS; ++i) {
    run_tick();
  }
  return 0;
}
