/* Bootloader logic on the native port: image descriptor checks, the install journal, the
 * install / confirm / revert flow, and power cuts at every flash operation of it. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <cmocka.h>

#include "boot_flow.h"
#include "boot_images.h"

#define OLD_BYTES 5000u
#define NEW_BYTES 7000u

static int setup(void **state) {
  (void)state;
  foot_native_reset();
  foot_native_flash_writable_from(FOOT_APP_ADDR); /* the bootloader's rights */
  return 0;
}

static foot_image_status check_at(uint32_t addr, foot_image_desc *d) {
  return foot_image_check(addr, FOOT_APP_SLOT_BYTES, FOOT_APP_ADDR, d);
}

static void test_descriptor_checks(void **state) {
  (void)state;
  foot_image_desc d;
  test_image_put(FOOT_APP_ADDR, OLD_BYTES, 0x010203u, 1);
  assert_int_equal(check_at(FOOT_APP_ADDR, &d), FOOT_IMAGE_OK);
  assert_int_equal(d.version, 0x010203u);
  assert_int_equal(d.image_size, OLD_BYTES);
  uint8_t *img = foot_native_flash(FOOT_APP_ADDR);
  /* Each field broken in turn, restored after. */
  struct {
    uint32_t offset;
    uint8_t xor_mask;
    foot_image_status want;
  } cases[] = {
      {FOOT_IMAGE_DESC_OFFSET + 0, 0x01, FOOT_IMAGE_NO_DESCRIPTOR},
      {FOOT_IMAGE_DESC_OFFSET + 4, 0x02, FOOT_IMAGE_NO_DESCRIPTOR},
      {FOOT_IMAGE_DESC_OFFSET + 8, 0x01, FOOT_IMAGE_WRONG_BOARD},
      {FOOT_IMAGE_DESC_OFFSET + 19, 0x01, FOOT_IMAGE_BAD_SIZE}, /* + 16 MiB */
      {3, 0x10, FOOT_IMAGE_BAD_VECTORS},                        /* SP 0x30.. */
      {0, 0x04, FOOT_IMAGE_BAD_VECTORS},                        /* SP not 8-aligned */
      {4, 0x01, FOOT_IMAGE_BAD_VECTORS},                        /* reset vector not Thumb */
      {7, 0x01, FOOT_IMAGE_BAD_VECTORS},                        /* reset vector outside */
      {FOOT_IMAGE_DESC_OFFSET + 12, 0x01, FOOT_IMAGE_BAD_CRC},  /* version changed */
      {OLD_BYTES - 1u, 0x80, FOOT_IMAGE_BAD_CRC},               /* last byte */
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    img[cases[i].offset] ^= cases[i].xor_mask;
    foot_image_status st = check_at(FOOT_APP_ADDR, &d);
    if (st != cases[i].want) {
      fail_msg("case %zu (offset %u): %s, expected %s", i, cases[i].offset, foot_image_status_name(st),
               foot_image_status_name(cases[i].want));
    }
    img[cases[i].offset] ^= cases[i].xor_mask;
  }
  /* Fewer bytes present than the descriptor says; a bigger declared size than the slot. */
  assert_int_equal(foot_image_check(FOOT_APP_ADDR, OLD_BYTES - 1u, FOOT_APP_ADDR, &d), FOOT_IMAGE_TRUNCATED);
  assert_int_equal(check_at(FOOT_APP_ADDR, &d), FOOT_IMAGE_OK);
  /* Erased flash is not an application. */
  assert_int_equal(check_at(FOOT_STAGING_ADDR, &d), FOOT_IMAGE_NO_DESCRIPTOR);
}

static void test_crc_reads_its_own_field_as_zero_in_any_slicing(void **state) {
  (void)state;
  static uint8_t buf[600];
  test_image_make(buf, sizeof buf, 1, 3);
  uint32_t whole = foot_crc32_final(foot_image_crc_update(FOOT_CRC32_INIT, 0, buf, sizeof buf));
  assert_int_equal(whole, foot_le32(buf + FOOT_IMAGE_CRC_OFFSET));
  for (uint32_t step = 1; step < 40; ++step) {
    uint32_t crc = FOOT_CRC32_INIT;
    for (uint32_t off = 0; off < sizeof buf; off += step) {
      uint32_t n = sizeof buf - off < step ? sizeof buf - off : step;
      crc = foot_image_crc_update(crc, off, buf + off, n);
    }
    assert_int_equal(foot_crc32_final(crc), whole);
  }
}

static void test_journal_records(void **state) {
  (void)state;
  foot_journal j;
  foot_journal_scan(&j);
  assert_false(j.session);
  assert_int_equal(foot_journal_phase(&j), FOOT_PHASE_IDLE);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_REQUEST, 0, 4), FOOT_HAL_OK);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_STEP, 0, 0), FOOT_HAL_OK);
  /* A cut record (garbage) is skipped; the next goes behind it. */
  memset(foot_native_flash(FOOT_JOURNAL_ADDR + 16u), 0x5A, 8);
  foot_journal_scan(&j);
  assert_true(j.session);
  assert_int_equal(j.pages, 4);
  assert_int_equal(j.steps_done[0], 1);
  assert_int_equal(j.bad_records, 1);
  assert_int_equal(j.next_free, 3);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_STEP, 0, 1), FOOT_HAL_OK);
  foot_journal_scan(&j);
  assert_int_equal(j.steps_done[0], 2);
  assert_int_equal(foot_journal_phase(&j), FOOT_PHASE_INSTALLING);
  /* The check covers the record's index: a record copied elsewhere does not count. */
  memcpy(foot_native_flash(FOOT_JOURNAL_ADDR + 8u * 4u), foot_native_flash(FOOT_JOURNAL_ADDR + 8u), 8);
  foot_journal_scan(&j);
  assert_int_equal(j.steps_done[0], 2);
  assert_int_equal(j.bad_records, 2);
  /* Without a valid request at index 0 there is no session, whatever follows. */
  foot_native_flash(FOOT_JOURNAL_ADDR)[1] ^= 1u;
  foot_journal_scan(&j);
  assert_false(j.session);
  assert_int_equal(foot_journal_phase(&j), FOOT_PHASE_IDLE);
  assert_int_equal(foot_journal_pages_for(4096, 4097), 3);
}

/* Old image in the slot, a new one staged, the install requested (as the application does). */
static void stage_install(void) {
  test_image_put(FOOT_APP_ADDR, OLD_BYTES, 0x000100u, 11);
  test_image_put(FOOT_STAGING_ADDR, NEW_BYTES, 0x000200u, 22);
  foot_journal j;
  foot_journal_scan(&j);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_REQUEST, 0, foot_journal_pages_for(OLD_BYTES, NEW_BYTES)),
                   FOOT_HAL_OK);
}

static void confirm(void) {
  foot_journal j;
  foot_journal_scan(&j);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_CONFIRM, 0, 0), FOOT_HAL_OK);
}

static void test_idle_boots_a_valid_slot_only(void **state) {
  (void)state;
  foot_boot_result r;
  foot_boot_run(&r, NULL);
  assert_false(r.jump);
  assert_int_equal(r.slot, FOOT_IMAGE_NO_DESCRIPTOR);
  test_image_put(FOOT_APP_ADDR, OLD_BYTES, 5, 1);
  foot_boot_run(&r, NULL);
  assert_true(r.jump);
  assert_int_equal(r.phase, FOOT_PHASE_IDLE);
  assert_int_equal(r.entry, FOOT_APP_ADDR + 0x61u);
  assert_int_equal(r.initial_sp, FOOT_SRAM_ADDR + 0x6000u);
}

static void test_install_then_confirm(void **state) {
  (void)state;
  stage_install();
  foot_boot_result r;
  foot_boot_run(&r, NULL);
  assert_true(r.jump);
  assert_int_equal(r.phase, FOOT_PHASE_TRIAL);
  assert_int_equal(r.desc.version, 0x200u);
  assert_int_equal(r.steps_run, 4 * FOOT_SWAP_STEPS_PER_PAGE);
  foot_image_desc d; /* the previous image waits in the staging area */
  assert_int_equal(check_at(FOOT_STAGING_ADDR, &d), FOOT_IMAGE_OK);
  assert_int_equal(d.version, 0x100u);
  confirm();
  for (int boot = 0; boot < 5; ++boot) {
    foot_boot_run(&r, NULL);
    assert_true(r.jump);
    assert_int_equal(r.phase, FOOT_PHASE_CONFIRMED);
    assert_int_equal(r.desc.version, 0x200u);
  }
}

static void test_unconfirmed_image_is_reverted_after_max_trials(void **state) {
  (void)state;
  stage_install();
  foot_boot_result r;
  for (unsigned boot = 0; boot < FOOT_BOOT_MAX_TRIALS; ++boot) {
    foot_boot_run(&r, NULL); /* each boot: the new image, then a watchdog reset */
    assert_true(r.jump);
    assert_int_equal(r.phase, FOOT_PHASE_TRIAL);
    assert_int_equal(r.desc.version, 0x200u);
  }
  foot_boot_run(&r, NULL);
  assert_true(r.jump);
  assert_int_equal(r.phase, FOOT_PHASE_REVERTED);
  assert_int_equal(r.desc.version, 0x100u);
  foot_boot_run(&r, NULL);
  assert_int_equal(r.desc.version, 0x100u);
}

static void test_invalid_new_image_is_reverted_at_once(void **state) {
  (void)state;
  stage_install();
  foot_native_flash(FOOT_STAGING_ADDR + 3000u)[0] ^= 0xFFu; /* corrupt after its verification */
  foot_boot_result r;
  foot_boot_run(&r, NULL);
  assert_true(r.jump);
  assert_int_equal(r.phase, FOOT_PHASE_REVERTED);
  assert_int_equal(r.desc.version, 0x100u);
}

/* Installed from the bootloader over an erased slot: the staging slot then holds no way
 * back. A new image that keeps failing its trial boots is not started forever: after
 * FOOT_BOOT_MAX_TRIALS the bootloader stays (and serves on the bus, service.c). */
static void test_failing_image_without_way_back_stays_in_the_bootloader(void **state) {
  (void)state;
  test_image_put(FOOT_STAGING_ADDR, NEW_BYTES, 0x000200u, 22);
  foot_journal j;
  foot_journal_scan(&j);
  assert_int_equal(foot_journal_append(&j, FOOT_JREC_REQUEST, 0, foot_journal_pages_for(0, NEW_BYTES)), FOOT_HAL_OK);
  foot_boot_result r;
  for (unsigned boot = 0; boot < FOOT_BOOT_MAX_TRIALS; ++boot) {
    foot_boot_run(&r, NULL);
    assert_true(r.jump);
    assert_int_equal(r.phase, FOOT_PHASE_TRIAL);
    assert_int_equal(r.desc.version, 0x200u);
  }
  foot_boot_run(&r, NULL);
  assert_false(r.jump);
  assert_int_equal(r.flash, FOOT_HAL_OK); /* no error: the service runs */
  assert_int_equal(r.phase, FOOT_PHASE_TRIAL);
  assert_int_equal(r.slot, FOOT_IMAGE_OK);
}

/* One scenario: cut the power at the nth flash operation from the install request on, then
 * boot (the cut boot and those after it) as the board would: `boots` resets in all, the new
 * image confirming itself at boot `confirm_at` (0: never). Every boot after the cut must
 * start a valid image, old or new: a boot that does not jump is a bricked foot. */
typedef struct {
  unsigned cuts, bricked, ended_new, ended_old;
} sweep_stats;

static void cut_scenario(uint64_t nth, uint32_t seed, unsigned confirm_at, sweep_stats *s) {
  foot_native_reset();
  foot_native_flash_writable_from(FOOT_APP_ADDR);
  stage_install();
  foot_native_flash_cut_at(nth, seed);
  foot_boot_result r = {0};
  bool cut_seen = false;
  for (unsigned boot = 1; boot <= FOOT_BOOT_MAX_TRIALS + 3u; ++boot) {
    foot_boot_run(&r, NULL);
    if (foot_native_flash_cut()) { /* power lost during this boot: back on, boot again */
      cut_seen = true;
      foot_native_flash_restore();
      continue;
    }
    if (!r.jump) {
      s->bricked++;
      return;
    }
    if (confirm_at != 0u && boot >= confirm_at && r.phase == FOOT_PHASE_TRIAL) {
      foot_journal j; /* what the application does once it is healthy */
      foot_journal_scan(&j);
      (void)foot_journal_append(&j, FOOT_JREC_CONFIRM, 0, 0);
      if (foot_native_flash_cut()) {
        cut_seen = true;
        foot_native_flash_restore();
      }
    }
  }
  if (!cut_seen) return; /* the cut point lay beyond this scenario's operations */
  s->cuts++;
  if (r.desc.version == 0x200u) s->ended_new++;
  if (r.desc.version == 0x100u) s->ended_old++;
}

static void test_power_cut_at_every_flash_operation(void **state) {
  (void)state;
  sweep_stats confirmed = {0}, reverted = {0};
  /* Install + first boot (+ confirm): a cut at each operation, two seeds for the undefined
   * bytes; then the revert path (never confirmed), likewise. */
  for (uint64_t n = 1; n < 20000u; ++n) {
    unsigned before = confirmed.cuts;
    cut_scenario(n, (uint32_t)n, 1, &confirmed);
    if (confirmed.cuts == before) break;
  }
  for (uint64_t n = 1; n < 40000u; n += 3u) {
    unsigned before = reverted.cuts;
    cut_scenario(n, (uint32_t)n * 7u, 0, &reverted);
    if (reverted.cuts == before) break;
  }
  printf(
      "power-cut sweep (native): install+confirm %u cuts (%u ended new, %u old), "
      "unconfirmed+revert %u cuts (%u ended new, %u old), bricked %u\n",
      confirmed.cuts, confirmed.ended_new, confirmed.ended_old, reverted.cuts, reverted.ended_new, reverted.ended_old,
      confirmed.bricked + reverted.bricked);
  assert_int_equal(confirmed.bricked + reverted.bricked, 0);
  assert_true(confirmed.cuts + reverted.cuts >= 1000u);
  assert_int_equal(confirmed.ended_new, confirmed.cuts); /* confirmed: the new image stays */
  assert_int_equal(reverted.ended_old, reverted.cuts);   /* never confirmed: the old is back */
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup(test_descriptor_checks, setup),
      cmocka_unit_test_setup(test_crc_reads_its_own_field_as_zero_in_any_slicing, setup),
      cmocka_unit_test_setup(test_journal_records, setup),
      cmocka_unit_test_setup(test_idle_boots_a_valid_slot_only, setup),
      cmocka_unit_test_setup(test_install_then_confirm, setup),
      cmocka_unit_test_setup(test_unconfirmed_image_is_reverted_after_max_trials, setup),
      cmocka_unit_test_setup(test_invalid_new_image_is_reverted_at_once, setup),
      cmocka_unit_test_setup(test_failing_image_without_way_back_stays_in_the_bootloader, setup),
      cmocka_unit_test_setup(test_power_cut_at_every_flash_operation, setup),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
