/* Foot services that must be safe while the robot stands on the foot: a tare, a calibration
 * write and a config save are refused under load (with a status code the host sees), the
 * config lives in an A/B pair of pages (a foot with a bad page A boots from B and says so, a
 * failed save keeps the previous node ID), and an update begin erases the staging area in the
 * background while FootState keeps streaming. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "bench_rig.h"
#include "foot/config.h"
#include "foot/fw_update.h"
#include "foot_native.h"
#include "test_helpers.h"

#define BRINGUP 200u
#define STATE_LH 0x023u
#define HEARTBEAT_LH 0x063u
#define COMMAND_LH 0x073u
#define PARAM_REQUEST_LH 0x083u
#define FW_CONTROL_LH 0x0A3u
#define FW_STATUS_LH 0x0C3u
#define PARAM_REPLY_LH 0x093u
#define CMD_TARE 2.0
#define STATUS_REFUSED_LOADED 1.0
#define PARAM_REFUSED_LOADED 5.0

static void command(double cmd) {
  const char *names[] = {"Command"};
  assert_true(rig_send(COMMAND_LH, names, &cmd, 1));
}

static void hint_lh(double hint) {
  const char *names[] = {"Hint_LH"};
  assert_true(rig_send(0x03F, names, &hint, 1));
}

static double param(uint8_t op, uint16_t id, double value, double *status) {
  return rig_param(PARAM_REQUEST_LH, op, id, value, status);
}

/* Runs until the next heartbeat is in. */
static void next_heartbeat(void) {
  uint32_t seen = R.frames_seen[HEARTBEAT_LH];
  for (int i = 0; i < 200 && R.frames_seen[HEARTBEAT_LH] == seen; ++i) rig_run(1);
  assert_true(R.frames_seen[HEARTBEAT_LH] > seen);
}

static void test_tare_refused_in_stance(void **state) {
  (void)state;
  rig_boot(3);
  rig_set_wrench(0, 0, 250, 0, 0, 0); /* standing on the foot */
  rig_run(BRINGUP);
  assert_near(rig_value(STATE_LH, "Contact"), 1, 0);
  command(CMD_TARE);
  rig_run(600); /* longer than a tare would take */
  assert_near(rig_value(STATE_LH, "WrenchValid"), 1, 0);
  assert_near(rig_value(STATE_LH, "Force_Z"), 250, 0.1); /* not zeroed */
  assert_near(rig_value(STATE_LH, "Contact"), 1, 0);
  next_heartbeat();
  assert_near(rig_value(HEARTBEAT_LH, "LastCommand"), CMD_TARE, 0);
  assert_near(rig_value(HEARTBEAT_LH, "LastCommandStatus"), STATUS_REFUSED_LOADED, 0);
  assert_near(rig_value(HEARTBEAT_LH, "CommandsRefused"), 1, 0);

  /* Hinted stance counts as loaded even below the contact threshold (touch-down). */
  rig_set_wrench(0, 0, 10, 0, 0, 0);
  hint_lh(2);
  rig_run(20);
  hint_lh(2);
  command(CMD_TARE);
  rig_run(5);
  assert_false(foot_ft_tare_running(&R.app.ft));
  next_heartbeat();
  assert_near(rig_value(HEARTBEAT_LH, "CommandsRefused"), 2, 0);

  /* Lifted (hinted swing, force below the off threshold): accepted and zeroes the offset. */
  hint_lh(1);
  rig_run(20);
  hint_lh(1);
  command(CMD_TARE);
  rig_run(5);
  assert_true(foot_ft_tare_running(&R.app.ft));
  for (int i = 0; i < 12; ++i) {
    hint_lh(1);
    rig_run(50);
  }
  assert_near(rig_value(STATE_LH, "Force_Z"), 0, 0.1);
  next_heartbeat();
  assert_near(rig_value(HEARTBEAT_LH, "LastCommandStatus"), 0, 0);
  assert_near(rig_value(HEARTBEAT_LH, "CommandsRefused"), 2, 0);
}

static void test_bad_set_mode_reports_bad_argument(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(BRINGUP);
  const char *names[] = {"Command", "Mode", "StateRate_hz", "RawRate_hz"};
  const double bad_rate[] = {1, 1, 333, 0};
  assert_true(rig_send(COMMAND_LH, names, bad_rate, 4));
  next_heartbeat();
  assert_near(rig_value(HEARTBEAT_LH, "LastCommand"), 1, 0);
  assert_near(rig_value(HEARTBEAT_LH, "LastCommandStatus"), 2, 0);
  assert_near(rig_value(HEARTBEAT_LH, "StateRate_hz"), 400, 0);
}

static void test_calibration_and_save_refused_while_loaded(void **state) {
  (void)state;
  rig_boot(3);
  rig_set_wrench(0, 0, 250, 0, 0, 0);
  rig_run(BRINGUP);
  double st;
  uint32_t erases = foot_native_flash_erases();
  assert_near(param(1, 0x0102, 12.5, &st), 0.0, 0); /* C[0][2]: the value in effect, unchanged */
  assert_near(st, PARAM_REFUSED_LOADED, 0);
  param(1, 0x0131, 0.01, &st); /* bridge offset 1 */
  assert_near(st, PARAM_REFUSED_LOADED, 0);
  param(2, 0, 0, &st); /* save */
  assert_near(st, PARAM_REFUSED_LOADED, 0);
  assert_int_equal(foot_native_flash_erases(), erases);   /* the flash was not touched */
  assert_near(param(1, 0x0001, 0.002, &st), 0.002, 1e-9); /* a filter gain is not calibration */
  assert_near(st, 0, 0);
  assert_near(rig_value(STATE_LH, "Force_Z"), 250, 0.1);
  /* Unloaded, the same requests go through. */
  rig_set_wrench(0, 0, 0, 0, 0, 0);
  rig_run(20);
  assert_near(param(1, 0x0102, 12.5, &st), 12.5, 0);
  assert_near(st, 0, 0);
  param(2, 0, 0, &st);
  assert_near(st, 0, 0);
}

/* Boots the app again on the board's current flash (a reset), with a fresh host decoder. */
static void reboot_on_current_flash(void) {
  memset(&R.host_rx, 0, sizeof R.host_rx);
  memset(R.frames_seen, 0, sizeof R.frames_seen);
  foot_app_init(&R.app);
  rig_run(BRINGUP);
}

static void test_bad_page_a_boots_from_b_and_says_so(void **state) {
  (void)state;
  rig_boot(3); /* page A: node LH, sequence 0 */
  foot_config b;
  foot_config_defaults(&b);
  b.node_id = 3;
  b.contact_on_n = 45.0f;
  uint8_t page[FOOT_CONFIG_PAGE_BYTES];
  foot_config_serialize_seq(&b, 0, page);
  memcpy(foot_native_flash(FOOT_CONFIG_B_ADDR), page, sizeof page);
  foot_native_flash(FOOT_CONFIG_ADDR)[20] ^= 0x40u; /* page A: bad CRC */
  reboot_on_current_flash();
  assert_int_equal(foot_native_can_node(), 3); /* not the defaults' LF */
  assert_near(rig_value(STATE_LH, "Fault_Config"), 0, 0);
  next_heartbeat();
  assert_near(rig_value(HEARTBEAT_LH, "NodeId"), 3, 0);
  assert_near(rig_value(HEARTBEAT_LH, "ConfigValid"), 1, 0);
  assert_near(rig_value(HEARTBEAT_LH, "ConfigPageB"), 1, 0);
  assert_near(R.app.cfg.contact_on_n, 45.0, 0);
  /* A save writes page A again (B stays as the backup) and the foot reports A. */
  double st;
  param(2, 0, 0, &st);
  assert_near(st, 0, 0);
  next_heartbeat();
  assert_near(rig_value(HEARTBEAT_LH, "ConfigPageB"), 0, 0);
  assert_int_equal(foot_config_sequence(foot_native_flash(FOOT_CONFIG_ADDR)), 1);
}

static void test_failed_save_keeps_node_and_calibration(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(BRINGUP);
  double st;
  param(1, 0x0200, 2, &st); /* node ID RF, takes effect after save + reboot */
  assert_near(st, 0, 0);
  param(1, 0x0100, 777, &st);
  assert_near(st, 0, 0);
  foot_native_flash_fail_next(); /* the erase of the other page fails */
  param(2, 0, 0, &st);
  assert_near(st, 4, 0); /* flash_error */
  reboot_on_current_flash();
  assert_int_equal(foot_native_can_node(), 3); /* still LH, not the defaults' LF */
  assert_near(R.app.cfg.cal[0], 800.0, 0);
  assert_int_equal(R.app.cfg_status, FOOT_CONFIG_OK);
}

/* The longest run of ticks without a FootState from this foot, over `ticks` ticks or until
 * the update leaves `erasing`. */
static uint32_t longest_state_gap(uint32_t ticks, uint32_t *ran) {
  uint32_t gap = 0, longest = 0, seen = R.frames_seen[STATE_LH];
  for (*ran = 0; *ran < ticks; ++*ran) {
    rig_run(1);
    if (R.frames_seen[STATE_LH] != seen) {
      seen = R.frames_seen[STATE_LH];
      gap = 0;
    } else if (++gap > longest) {
      longest = gap;
    }
    if (R.app.fw.state != SF_FW_STATE_ERASING) break;
  }
  return longest + 1u; /* ticks from one frame to the next */
}

static void test_update_begin_erases_in_the_background(void **state) {
  (void)state;
  rig_boot(3);
  rig_set_wrench(0, 0, 250, 0, 0, 0);
  rig_run(BRINGUP);
  memset(foot_native_flash(FOOT_FW_STAGING_ADDR), 0x00, FOOT_FW_STAGING_BYTES); /* old image */
  uint32_t kicks = foot_native_watchdog_kicks(), erases = foot_native_flash_erases();
  const char *names[] = {"Op", "ImageSize", "ImageCrc32"};
  const double begin[] = {0, FOOT_FW_STAGING_BYTES, 0};
  assert_true(rig_send(FW_CONTROL_LH, names, begin, 3));
  rig_run(1);
  assert_near(rig_value(FW_STATUS_LH, "State"), 5, 0); /* erasing */
  uint32_t ran = 0;
  uint32_t gap = longest_state_gap(5000, &ran);
  print_message("update begin of %u KiB: erased in %u ticks, longest FootState gap %u ticks\n",
                FOOT_FW_STAGING_BYTES / 1024u, ran + 1u, gap);
  assert_int_equal(R.app.fw.state, SF_FW_STATE_RECEIVING);
  assert_near(rig_value(FW_STATUS_LH, "State"), 1, 0); /* the status frame said so */
  assert_int_equal(foot_native_flash_erases() - erases, FOOT_FW_STAGING_BYTES / FOOT_FLASH_PAGE_BYTES);
  assert_true(gap <= 3u); /* 400 Hz on the 1 ms loop: 2 or 3 ticks */
  /* every page of the staging area (112, as large as the slot), 22 ms each, one after the other */
  assert_true(ran >= FOOT_FW_STAGING_BYTES / FOOT_FLASH_PAGE_BYTES * 22u - 2u);
  assert_true(foot_native_watchdog_kicks() - kicks >= ran);
  assert_near(rig_value(STATE_LH, "Force_Z"), 250, 0.1);
  assert_near(rig_value(STATE_LH, "WrenchValid"), 1, 0);
  for (uint32_t i = 0; i < FOOT_FW_STAGING_BYTES; ++i) {
    if (foot_native_flash(FOOT_FW_STAGING_ADDR)[i] != 0xFFu) fail_msg("staging byte %u not erased", i);
  }
  assert_int_equal(foot_config_load_pair(&(foot_config){0}, NULL), FOOT_CONFIG_OK); /* config pages kept */
}

static void test_abort_during_erase_then_begin_again(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(10);
  const char *names[] = {"Op", "ImageSize", "ImageCrc32"};
  const double begin[] = {0, 3 * FOOT_FLASH_PAGE_BYTES, 0}, abort_op[] = {2, 0, 0};
  assert_true(rig_send(FW_CONTROL_LH, names, begin, 3));
  rig_run(5);
  assert_true(foot_native_flash_busy());
  assert_true(rig_send(FW_CONTROL_LH, names, abort_op, 3));
  rig_run(1);
  assert_near(rig_value(FW_STATUS_LH, "State"), 4, 0); /* aborted */
  memset(foot_native_flash(FOOT_FW_STAGING_ADDR), 0x00, 3 * FOOT_FLASH_PAGE_BYTES);
  assert_true(rig_send(FW_CONTROL_LH, names, begin, 3));
  rig_run(200);
  assert_int_equal(R.app.fw.state, SF_FW_STATE_RECEIVING);
  for (uint32_t i = 0; i < 3 * FOOT_FLASH_PAGE_BYTES; ++i) {
    if (foot_native_flash(FOOT_FW_STAGING_ADDR)[i] != 0xFFu) fail_msg("staging byte %u not erased", i);
  }
  /* A failing page erase ends the transfer with error flash and a status frame. */
  foot_native_flash_fail_next();
  assert_true(rig_send(FW_CONTROL_LH, names, begin, 3));
  rig_run(100);
  assert_near(rig_value(FW_STATUS_LH, "State"), 3, 0);
  assert_near(rig_value(FW_STATUS_LH, "Error"), 3, 0);
}

static void test_save_runs_in_the_background(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(BRINGUP);
  double st;
  param(1, 0x0010, 52.5, &st);
  assert_near(st, 0, 0);
  const char *names[] = {"Op", "ParamId", "Value"};
  const double save[] = {2, 0x0010, 0};
  assert_true(rig_send(PARAM_REQUEST_LH, names, save, 3));
  R.frames_seen[PARAM_REPLY_LH] = 0;
  uint32_t ticks = 0, gap = 0, longest = 0, seen = R.frames_seen[STATE_LH];
  while (R.frames_seen[PARAM_REPLY_LH] == 0u && ticks < 200u) {
    rig_run(1);
    ticks++;
    if (R.frames_seen[STATE_LH] != seen) {
      seen = R.frames_seen[STATE_LH];
      gap = 0;
    } else if (++gap > longest) {
      longest = gap;
    }
  }
  print_message("config save: answered after %u ticks, longest FootState gap %u ticks\n", ticks, longest + 1u);
  assert_near(rig_value(PARAM_REPLY_LH, "Status"), 0, 0);
  assert_near(rig_value(PARAM_REPLY_LH, "Value"), 52.5, 0); /* the echo of the saved parameter */
  assert_true(ticks >= 22u && ticks <= 30u);                /* one page erase + 3 program steps */
  assert_true(longest + 1u <= 3u);
  foot_config saved;
  foot_config_page page;
  assert_int_equal(foot_config_load_pair(&saved, &page), FOOT_CONFIG_OK);
  assert_int_equal(page, FOOT_CONFIG_PAGE_B);
  assert_near(saved.contact_on_n, 52.5, 0);
  assert_int_equal(R.app.cfg_page, FOOT_CONFIG_PAGE_B);
}

static void test_one_flash_job_at_a_time(void **state) {
  (void)state;
  rig_boot(3);
  rig_run(10);
  const char *names[] = {"Op", "ImageSize", "ImageCrc32"};
  const double begin[] = {0, 2 * FOOT_FLASH_PAGE_BYTES, 0};
  assert_true(rig_send(FW_CONTROL_LH, names, begin, 3));
  rig_run(2);
  double st;
  param(2, 0, 0, &st);
  assert_near(st, 6, 0); /* busy: the update is erasing */
  rig_run(60);
  assert_int_equal(R.app.fw.state, SF_FW_STATE_RECEIVING);
  /* An update begin during a save waits for the save's erase, then erases its own pages. */
  const char *pnames[] = {"Op", "ParamId", "Value"};
  const double save[] = {2, 0, 0};
  assert_true(rig_send(PARAM_REQUEST_LH, pnames, save, 3));
  rig_run(2);
  assert_true(R.app.save.active);
  memset(foot_native_flash(FOOT_FW_STAGING_ADDR), 0x00, 2 * FOOT_FLASH_PAGE_BYTES);
  assert_true(rig_send(FW_CONTROL_LH, names, begin, 3));
  rig_run(100);
  assert_false(R.app.save.active);
  assert_near(rig_value(PARAM_REPLY_LH, "Status"), 0, 0);
  assert_int_equal(R.app.fw.state, SF_FW_STATE_RECEIVING);
  for (uint32_t i = 0; i < 2 * FOOT_FLASH_PAGE_BYTES; ++i) {
    if (foot_native_flash(FOOT_FW_STAGING_ADDR)[i] != 0xFFu) fail_msg("staging byte %u not erased", i);
  }
  assert_int_equal(R.app.cfg_page, FOOT_CONFIG_PAGE_B);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_tare_refused_in_stance),
      cmocka_unit_test(test_bad_set_mode_reports_bad_argument),
      cmocka_unit_test(test_calibration_and_save_refused_while_loaded),
      cmocka_unit_test(test_bad_page_a_boots_from_b_and_says_so),
      cmocka_unit_test(test_failed_save_keeps_node_and_calibration),
      cmocka_unit_test(test_update_begin_erases_in_the_background),
      cmocka_unit_test(test_abort_during_erase_then_begin_again),
      cmocka_unit_test(test_save_runs_in_the_background),
      cmocka_unit_test(test_one_flash_job_at_a_time),
  };
  return cmocka_run_group_tests_name("firmware_services", tests, NULL, NULL);
}
