/* The application side of a firmware update on the native port, through its frames: the
 * transfer, each refusal with its own code (the running image untouched), install (journal
 * request, reboot), confirm by command and by health, and begin refused on a trial image.
 * And the bootloader's service on the bus (boot/service.c) over an erased slot: its
 * heartbeat, its refusals, an install that the bootloader then swaps in and starts. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>

#include "bench_rig.h"
#include "boot_flow.h"
#include "boot_images.h"
#include "service.h"
#include "foot/boot_journal.h"
#include "foot/crc32.h"
#include "foot_native.h"
#include "test_helpers.h"

#define CONTROL 0x0A3u
#define DATA 0x0B3u
#define STATUS 0x0C3u
#define HEARTBEAT 0x063u
#define RUNNING_VERSION ((FOOT_FW_VERSION_MAJOR << 16) | (FOOT_FW_VERSION_MINOR << 8) | FOOT_FW_VERSION_PATCH)
#define NEWER (RUNNING_VERSION + 1u)
#define IMAGE_BYTES 3000u

static uint8_t image[FOOT_APP_SLOT_BYTES];
static uint8_t running[IMAGE_BYTES];

enum { ST_RECEIVING = 1, ST_VERIFIED = 2, ST_ERROR = 3, ST_INSTALLING = 6 };

/* A foot running a valid image of its own version in the slot. */
static int setup(void **state) {
  (void)state;
  rig_boot(3);
  test_image_put(FOOT_APP_ADDR, IMAGE_BYTES, RUNNING_VERSION, 99);
  memcpy(running, foot_native_flash(FOOT_APP_ADDR), IMAGE_BYTES);
  rig_restart();
  rig_run(10);
  return 0;
}

static void control(double op, double size, double crc, double allow_downgrade) {
  const char *names[] = {"Op", "ImageSize", "ImageCrc32", "AllowDowngrade"};
  const double v[] = {op, size, crc, allow_downgrade};
  assert_true(rig_send(CONTROL, names, v, 4));
}

static double status(const char *name) { return rig_value(STATUS, name); }

/* begin, wait for the erase, send the bytes in 48-byte chunks, commit, wait for the check. */
static void transfer(const uint8_t *bytes, uint32_t size, uint32_t crc, bool allow_downgrade) {
  control(0, size, crc, allow_downgrade);
  rig_run((size / FOOT_FLASH_PAGE_BYTES + 1u) * 23u + 2u);
  assert_near(status("State"), ST_RECEIVING, 0);
  for (uint32_t off = 0; off < size; off += 48u) {
    uint32_t n = size - off < 48u ? size - off : 48u;
    assert_true(rig_send_chunk(DATA, off, bytes + off, (uint8_t)n));
    rig_run(1);
  }
  assert_near(status("NextOffset"), size, 0);
  control(1, 0, 0, 0);
  rig_run(4);
}

static void assert_refused(double error) {
  assert_near(status("State"), ST_ERROR, 0);
  assert_near(status("Error"), error, 0);
  assert_memory_equal(foot_native_flash(FOOT_APP_ADDR), running, IMAGE_BYTES); /* untouched */
}

static void test_valid_image_verifies(void **state) {
  (void)state;
  test_image_make(image, IMAGE_BYTES, NEWER, 5);
  transfer(image, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), false);
  assert_near(status("State"), ST_VERIFIED, 0);
  assert_near(status("Error"), 0, 0);
  assert_memory_equal(foot_native_flash(FOOT_STAGING_ADDR), image, IMAGE_BYTES);
  assert_near(rig_value(HEARTBEAT, "BuildId"), 99, 0); /* the running image's */
  assert_near(rig_value(HEARTBEAT, "ImagePhase"), FOOT_PHASE_IDLE, 0);
}

static void test_each_bad_image_has_its_own_code(void **state) {
  (void)state;
  struct {
    const char *what;
    uint32_t offset;
    uint8_t xor_mask;
    bool restamp;
    double error;
  } cases[] = {
      {"wrong transfer CRC", 0, 0, false, 4},
      {"wrong board", FOOT_IMAGE_DESC_OFFSET + 8u, 0x01, true, 7},
      {"not an application: no descriptor", FOOT_IMAGE_DESC_OFFSET, 0xFF, true, 9},
      {"not an application: no vector table", 3, 0xFF, true, 9},
      {"image CRC", 1000, 0x01, false, 11},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    test_image_make(image, IMAGE_BYTES, NEWER, 5);
    image[cases[i].offset] ^= cases[i].xor_mask;
    if (cases[i].restamp) test_image_stamp(image, IMAGE_BYTES, 5);
    uint32_t crc = foot_crc32(image, IMAGE_BYTES) ^ (i == 0 ? 1u : 0u);
    transfer(image, IMAGE_BYTES, crc, false);
    if (status("Error") != cases[i].error) fail_msg("%s: error %g", cases[i].what, status("Error"));
    assert_refused(cases[i].error);
  }
  /* Truncated: the descriptor says more bytes than were sent. */
  test_image_make(image, IMAGE_BYTES, NEWER, 5);
  transfer(image, IMAGE_BYTES - 100u, foot_crc32(image, IMAGE_BYTES - 100u), false);
  assert_refused(8);
  /* A downgrade is refused unless begin allows it. */
  test_image_make(image, IMAGE_BYTES, RUNNING_VERSION - 1u, 5);
  transfer(image, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), false);
  assert_refused(10);
  transfer(image, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), true);
  assert_near(status("State"), ST_VERIFIED, 0);
  /* Oversize: larger than the slot. */
  control(0, FOOT_APP_SLOT_BYTES + 8u, 0, 0);
  rig_run(1);
  assert_refused(2);
}

static void test_out_of_order_and_repeated_chunks(void **state) {
  (void)state;
  test_image_make(image, IMAGE_BYTES, NEWER, 5);
  control(0, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), 0);
  rig_run(2 * 23 + 2);
  assert_true(rig_send_chunk(DATA, 0, image, 48));
  rig_run(1);
  assert_true(rig_send_chunk(DATA, 96, image + 96, 48)); /* ahead of NextOffset */
  rig_run(1);
  assert_near(status("Error"), 1, 0);
  assert_near(status("NextOffset"), 48, 0);
  assert_true(rig_send_chunk(DATA, 0, image, 48)); /* again */
  rig_run(1);
  assert_near(status("Error"), 6, 0);
  assert_near(status("NextOffset"), 48, 0);
  assert_near(status("State"), ST_RECEIVING, 0); /* the transfer goes on from NextOffset */
}

static void test_install_writes_the_request_and_reboots(void **state) {
  (void)state;
  test_image_make(image, IMAGE_BYTES, NEWER, 5);
  transfer(image, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), false);
  uint32_t reboots = foot_native_reboots();
  control(3, 0, 0, 0);
  rig_run(4 * 23 + 4); /* four journal pages erased in the background */
  assert_near(status("State"), ST_INSTALLING, 0);
  assert_true(foot_native_reboots() > reboots); /* the native port's reboot returns: it repeats */
  foot_journal j;
  foot_journal_scan(&j);
  assert_true(j.session);
  assert_int_equal(j.pages, 2);
  assert_int_equal(foot_journal_phase(&j), FOOT_PHASE_INSTALLING);
}

/* The journal as the bootloader leaves it after swapping a new image in. */
static void boot_on_trial(void) {
  foot_journal j;
  foot_journal_scan(&j);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_REQUEST, 0, 2), FOOT_HAL_OK);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_SWAP_DONE, 0, 0), FOOT_HAL_OK);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_TRIAL, 0, 0), FOOT_HAL_OK);
  rig_restart();
  rig_run(150);
}

static void test_trial_image_refuses_begin_and_confirms_on_command(void **state) {
  (void)state;
  boot_on_trial();
  assert_near(rig_value(HEARTBEAT, "ImagePhase"), FOOT_PHASE_TRIAL, 0);
  control(0, IMAGE_BYTES, 0, 0);
  rig_run(1);
  assert_near(status("Error"), 12, 0);
  control(4, 0, 0, 0);
  rig_run(150);
  assert_near(status("Error"), 0, 0);
  assert_near(rig_value(HEARTBEAT, "ImagePhase"), FOOT_PHASE_CONFIRMED, 0);
  foot_journal j;
  foot_journal_scan(&j);
  assert_int_equal(foot_journal_phase(&j), FOOT_PHASE_CONFIRMED);
}

static void test_trial_image_confirms_itself_when_healthy(void **state) {
  (void)state;
  boot_on_trial();
  rig_run(FOOT_FW_CONFIRM_HEALTHY_MS - 1000u);
  foot_journal j;
  foot_journal_scan(&j);
  assert_int_equal(foot_journal_phase(&j), FOOT_PHASE_TRIAL);
  rig_run(1500);
  foot_journal_scan(&j);
  assert_int_equal(foot_journal_phase(&j), FOOT_PHASE_CONFIRMED);
}

static foot_boot_service boot_service;
static void boot_tick(uint32_t elapsed) { foot_boot_service_tick(&boot_service, elapsed); }

/* The same board in its bootloader: the slot erased, the service on the bus. */
static int setup_bootloader(void **state) {
  (void)state;
  rig_boot(3);
  assert_int_equal(foot_boot_service_init(&boot_service, 0xB0070001u), FOOT_HAL_OK);
  R.tick = boot_tick;
  memset(running, 0xFF, IMAGE_BYTES); /* what the refusals must leave in the slot */
  rig_run(110);
  return 0;
}

static void test_bootloader_answers_and_refuses_bad_images(void **state) {
  (void)state;
  assert_near(rig_value(HEARTBEAT, "ImagePhase"), 6, 0); /* bootloader */
  assert_near(rig_value(HEARTBEAT, "BuildId"), 0xB0070001u, 0);
  assert_near(rig_value(HEARTBEAT, "FwVersionMinor"), FOOT_FW_VERSION_MINOR, 0);
  assert_near(rig_value(HEARTBEAT, "NodeId"), 3, 0);
  assert_near(rig_value(HEARTBEAT, "ConfigValid"), 1, 0);
  test_image_make(image, IMAGE_BYTES, NEWER, 5);
  image[FOOT_IMAGE_DESC_OFFSET + 8u] ^= 0x01u; /* another board */
  test_image_stamp(image, IMAGE_BYTES, 5);
  transfer(image, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), false);
  assert_refused(7);
  test_image_make(image, IMAGE_BYTES, NEWER, 5);
  image[1000] ^= 0x01u; /* after the stamp: the image's own CRC fails */
  transfer(image, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), false);
  assert_refused(11);
  test_image_make(image, IMAGE_BYTES, NEWER, 5);
  transfer(image, IMAGE_BYTES - 100u, foot_crc32(image, IMAGE_BYTES - 100u), false);
  assert_refused(8);
  /* Nothing runs to downgrade from: an older version verifies without AllowDowngrade. */
  test_image_make(image, IMAGE_BYTES, RUNNING_VERSION - 1u, 5);
  transfer(image, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), false);
  assert_near(status("State"), ST_VERIFIED, 0);
}

static void test_bootloader_installs_and_the_new_image_starts(void **state) {
  (void)state;
  test_image_make(image, IMAGE_BYTES, NEWER, 5);
  transfer(image, IMAGE_BYTES, foot_crc32(image, IMAGE_BYTES), false);
  assert_near(status("State"), ST_VERIFIED, 0);
  uint32_t reboots = foot_native_reboots();
  control(3, 0, 0, 0);
  rig_run(4 * 23 + 4);
  assert_near(status("State"), ST_INSTALLING, 0);
  assert_true(foot_native_reboots() > reboots);
  foot_journal j;
  foot_journal_scan(&j);
  assert_int_equal(j.pages, 2);                   /* the erased slot holds nothing to keep: the new image's pages */
  foot_native_flash_writable_from(FOOT_APP_ADDR); /* the reboot: the bootloader's swap */
  foot_boot_result r;
  foot_boot_run(&r, NULL);
  assert_true(r.jump);
  assert_int_equal(r.phase, FOOT_PHASE_TRIAL);
  assert_int_equal(r.desc.version, NEWER);
  assert_memory_equal(foot_native_flash(FOOT_APP_ADDR), image, IMAGE_BYTES);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_valid_image_verifies, setup),
      cmocka_unit_test_setup(test_each_bad_image_has_its_own_code, setup),
      cmocka_unit_test_setup(test_out_of_order_and_repeated_chunks, setup),
      cmocka_unit_test_setup(test_install_writes_the_request_and_reboots, setup),
      cmocka_unit_test_setup(test_trial_image_refuses_begin_and_confirms_on_command, setup),
      cmocka_unit_test_setup(test_trial_image_confirms_itself_when_healthy, setup),
      cmocka_unit_test_setup(test_bootloader_answers_and_refuses_bad_images, setup_bootloader),
      cmocka_unit_test_setup(test_bootloader_installs_and_the_new_image_starts, setup_bootloader),
  };
  return cmocka_run_group_tests_name("firmware_update", tests, NULL, NULL);
}
