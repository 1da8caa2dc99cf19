#include "foot/boot_journal.h"

#include "foot/crc32.h"
#include "foot/le.h"

static uint32_t record_check(const uint8_t rec[4], uint16_t index) {
  uint8_t buf[6] = {rec[0], rec[1], rec[2], rec[3], (uint8_t)index, (uint8_t)(index >> 8)};
  return foot_crc32(buf, sizeof buf);
}

static uint32_t record_addr(uint16_t index) { return FOOT_JOURNAL_ADDR + 8u * index; }

uint32_t foot_journal_page_addr(uint32_t page) { return FOOT_JOURNAL_ADDR + page * FOOT_FLASH_PAGE_BYTES; }

uint16_t foot_journal_pages_for(uint32_t old_bytes, uint32_t new_bytes) {
  uint32_t bytes = old_bytes > new_bytes ? old_bytes : new_bytes;
  return (uint16_t)((bytes + FOOT_FLASH_PAGE_BYTES - 1u) / FOOT_FLASH_PAGE_BYTES);
}

static bool erased(const uint8_t rec[8]) {
  for (int i = 0; i < 8; ++i) {
    if (rec[i] != 0xFFu) return false;
  }
  return true;
}

static void apply(foot_journal *j, const uint8_t rec[8]) {
  uint8_t a = rec[1];
  uint16_t b = foot_le16(rec + 2);
  switch (rec[0]) {
    case FOOT_JREC_STEP:
      if (a < 2u && b + 1u > j->steps_done[a]) j->steps_done[a] = (uint16_t)(b + 1u);
      break;
    case FOOT_JREC_SWAP_DONE:
      if (a < 2u) j->swap_done[a] = true;
      break;
    case FOOT_JREC_TRIAL:
      if (j->trials < 255u) j->trials++;
      break;
    case FOOT_JREC_CONFIRM: j->confirmed = true; break;
    default: j->bad_records++; break; /* a second request or an unknown type: ignored */
  }
}

void foot_journal_scan(foot_journal *j) {
  *j = (foot_journal){0};
  uint16_t i = 0;
  for (; i < FOOT_JOURNAL_RECORDS; ++i) {
    uint8_t rec[8];
    foot_hal_flash_read(record_addr(i), rec, sizeof rec);
    if (erased(rec)) break;
    bool valid = foot_le32(rec + 4) == record_check(rec, i);
    if (i == 0u) {
      j->session = valid && rec[0] == FOOT_JREC_REQUEST && foot_le16(rec + 2) > 0u;
      if (j->session) j->pages = foot_le16(rec + 2);
      if (!j->session) j->bad_records++;
      continue;
    }
    if (!valid) {
      j->bad_records++;
      continue;
    }
    if (j->session) apply(j, rec);
  }
  j->next_free = i;
}

foot_boot_phase foot_journal_phase(const foot_journal *j) {
  if (!j->session) return FOOT_PHASE_IDLE;
  if (!j->swap_done[0]) return FOOT_PHASE_INSTALLING;
  if (j->swap_done[1]) return FOOT_PHASE_REVERTED;
  if (j->steps_done[1] > 0u) return FOOT_PHASE_REVERTING;
  return j->confirmed ? FOOT_PHASE_CONFIRMED : FOOT_PHASE_TRIAL;
}

const char *foot_boot_phase_name(foot_boot_phase p) {
  static const char *const names[] = {"idle", "installing", "trial", "confirmed", "reverting", "reverted"};
  return (unsigned)p < sizeof names / sizeof names[0] ? names[p] : "?";
}

foot_hal_status foot_journal_append(foot_journal *j, foot_jrec_type type, uint8_t a, uint16_t b) {
  while (j->next_free < FOOT_JOURNAL_RECORDS) {
    uint16_t i = j->next_free++;
    uint8_t rec[8] = {(uint8_t)type, a, (uint8_t)b, (uint8_t)(b >> 8)};
    foot_put_le32(rec + 4, record_check(rec, i));
    foot_hal_status st = foot_hal_flash_program(record_addr(i), rec, sizeof rec);
    if (st == FOOT_HAL_OK) {
      uint8_t back[8];
      foot_hal_flash_read(record_addr(i), back, sizeof back);
      if (memcmp(back, rec, sizeof rec) == 0) {
        if (type == FOOT_JREC_REQUEST && i == 0u) {
          j->session = true;
          j->pages = b;
        } else if (j->session) {
          apply(j, rec);
        }
        return FOOT_HAL_OK;
      }
    } else if (st != FOOT_HAL_HW_ERROR) {
      return st;
    }
    j->bad_records++;                                        /* a double word that would not program: go past it */
    if (type == FOOT_JREC_REQUEST) return FOOT_HAL_HW_ERROR; /* only index 0 may hold it */
  }
  return FOOT_HAL_HW_ERROR;
}
