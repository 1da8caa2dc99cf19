#include "foot/config.h"

#include <math.h>
#include <string.h>

#include "foot/crc32.h"
#include "foot/le.h"

enum {
  OFF_MAGIC = 0x000,
  OFF_VERSION = 0x004,
  OFF_LENGTH = 0x006,
  OFF_PAYLOAD = 0x008,
  P_NODE = 0,
  P_SEQUENCE = 2,
  P_CAL = 4,
  P_OFFSET = 148,
  P_ON = 172,
  P_OFF = 176,
};

void foot_config_defaults(foot_config *cfg) {
  static const float diag[6] = {800.0f, 800.0f, 2000.0f, 20.0f, 20.0f, 20.0f};
  memset(cfg, 0, sizeof *cfg);
  cfg->node_id = FOOT_NODE_LF;
  for (int i = 0; i < 6; ++i) cfg->cal[i * 6 + i] = diag[i];
  cfg->contact_on_n = 40.0f;
  cfg->contact_off_n = 20.0f;
}

bool foot_config_valid(const foot_config *cfg) {
  if (cfg->node_id < FOOT_NODE_LF || cfg->node_id > FOOT_NODE_RH) return false;
  for (int i = 0; i < 36; ++i) {
    if (!isfinite(cfg->cal[i])) return false;
  }
  for (int i = 0; i < 6; ++i) {
    if (!isfinite(cfg->bridge_offset[i]) || fabsf(cfg->bridge_offset[i]) > 1.0f) return false;
  }
  return isfinite(cfg->contact_on_n) && isfinite(cfg->contact_off_n) && cfg->contact_off_n >= 0.0f &&
         cfg->contact_off_n < cfg->contact_on_n;
}

static bool all_erased(const uint8_t *p, size_t len) {
  for (size_t i = 0; i < len; ++i) {
    if (p[i] != 0xFFu) return false;
  }
  return true;
}

foot_config_status foot_config_parse(const uint8_t *page, size_t len, foot_config *cfg) {
  foot_config_defaults(cfg);
  if (len < OFF_PAYLOAD + 4u) return FOOT_CONFIG_BAD_LENGTH;
  if (all_erased(page, OFF_PAYLOAD)) return FOOT_CONFIG_ERASED;
  if (foot_le32(page + OFF_MAGIC) != FOOT_CONFIG_MAGIC) return FOOT_CONFIG_BAD_MAGIC;
  if (foot_le16(page + OFF_VERSION) != FOOT_CONFIG_VERSION) return FOOT_CONFIG_BAD_VERSION;
  size_t n = foot_le16(page + OFF_LENGTH);
  if (n != FOOT_CONFIG_PAYLOAD_BYTES || len < OFF_PAYLOAD + n + 4u) return FOOT_CONFIG_BAD_LENGTH;
  if (foot_crc32(page, OFF_PAYLOAD + n) != foot_le32(page + OFF_PAYLOAD + n)) {
    return FOOT_CONFIG_BAD_CRC;
  }
  const uint8_t *p = page + OFF_PAYLOAD;
  foot_config c;
  memset(&c, 0, sizeof c);
  c.node_id = p[P_NODE];
  for (int i = 0; i < 36; ++i) c.cal[i] = foot_le_f32(p + P_CAL + 4 * i);
  for (int i = 0; i < 6; ++i) c.bridge_offset[i] = foot_le_f32(p + P_OFFSET + 4 * i);
  c.contact_on_n = foot_le_f32(p + P_ON);
  c.contact_off_n = foot_le_f32(p + P_OFF);
  if (!foot_config_valid(&c)) return FOOT_CONFIG_BAD_VALUE;
  *cfg = c;
  return FOOT_CONFIG_OK;
}

void foot_config_serialize_seq(const foot_config *cfg, uint16_t sequence, uint8_t page[FOOT_CONFIG_PAGE_BYTES]) {
  memset(page, 0, FOOT_CONFIG_PAGE_BYTES);
  foot_put_le32(page + OFF_MAGIC, FOOT_CONFIG_MAGIC);
  foot_put_le16(page + OFF_VERSION, FOOT_CONFIG_VERSION);
  foot_put_le16(page + OFF_LENGTH, FOOT_CONFIG_PAYLOAD_BYTES);
  uint8_t *p = page + OFF_PAYLOAD;
  p[P_NODE] = cfg->node_id;
  foot_put_le16(p + P_SEQUENCE, sequence);
  for (int i = 0; i < 36; ++i) foot_put_le_f32(p + P_CAL + 4 * i, cfg->cal[i]);
  for (int i = 0; i < 6; ++i) foot_put_le_f32(p + P_OFFSET + 4 * i, cfg->bridge_offset[i]);
  foot_put_le_f32(p + P_ON, cfg->contact_on_n);
  foot_put_le_f32(p + P_OFF, cfg->contact_off_n);
  size_t body = OFF_PAYLOAD + FOOT_CONFIG_PAYLOAD_BYTES;
  foot_put_le32(page + body, foot_crc32(page, body));
}

uint16_t foot_config_sequence(const uint8_t page[FOOT_CONFIG_PAGE_BYTES]) {
  return foot_le16(page + OFF_PAYLOAD + P_SEQUENCE);
}

static const uint32_t page_addr[2] = {FOOT_CONFIG_ADDR, FOOT_CONFIG_B_ADDR};

/* Both pages: their status and sequence; returns the page to boot from (NONE: neither). */
static foot_config_page survey(foot_config_status st[2], uint16_t seq[2], foot_config *cfg) {
  uint8_t page[FOOT_CONFIG_PAGE_BYTES];
  foot_config c[2];
  for (int k = 0; k < 2; ++k) {
    foot_hal_flash_read(page_addr[k], page, sizeof page);
    st[k] = foot_config_parse(page, sizeof page, &c[k]);
    seq[k] = foot_config_sequence(page);
  }
  foot_config_page use = FOOT_CONFIG_PAGE_NONE;
  if (st[0] == FOOT_CONFIG_OK && st[1] == FOOT_CONFIG_OK) {
    /* Serial-number arithmetic: B is newer when it is ahead of A by 1..32767. */
    use = (int16_t)(uint16_t)(seq[1] - seq[0]) > 0 ? FOOT_CONFIG_PAGE_B : FOOT_CONFIG_PAGE_A;
  } else if (st[0] == FOOT_CONFIG_OK) {
    use = FOOT_CONFIG_PAGE_A;
  } else if (st[1] == FOOT_CONFIG_OK) {
    use = FOOT_CONFIG_PAGE_B;
  }
  if (cfg != NULL) *cfg = use == FOOT_CONFIG_PAGE_NONE ? c[0] : c[use]; /* c[0]: the defaults */
  return use;
}

foot_config_status foot_config_load_pair(foot_config *cfg, foot_config_page *page) {
  foot_config_status st[2];
  uint16_t seq[2];
  foot_config_page use = survey(st, seq, cfg);
  if (page != NULL) *page = use;
  return use == FOOT_CONFIG_PAGE_NONE ? st[0] : FOOT_CONFIG_OK;
}

/* The page a save writes (the one not in use) and its image with the next sequence. */
static uint32_t prepare(const foot_config *cfg, uint8_t page[FOOT_CONFIG_PAGE_BYTES], foot_config_page *target) {
  foot_config_status st[2];
  uint16_t seq[2];
  foot_config_page use = survey(st, seq, NULL);
  *target = use == FOOT_CONFIG_PAGE_A ? FOOT_CONFIG_PAGE_B : FOOT_CONFIG_PAGE_A;
  foot_config_serialize_seq(cfg, use == FOOT_CONFIG_PAGE_NONE ? 0u : (uint16_t)(seq[use] + 1u), page);
  return page_addr[*target];
}

static foot_hal_status read_back(uint32_t addr, const uint8_t page[FOOT_CONFIG_PAGE_BYTES]) {
  uint8_t back[FOOT_CONFIG_PAGE_BYTES];
  foot_hal_flash_read(addr, back, sizeof back);
  return memcmp(page, back, sizeof back) == 0 ? FOOT_HAL_OK : FOOT_HAL_HW_ERROR;
}

foot_hal_status foot_config_save_pair(const foot_config *cfg, foot_config_page *written) {
  if (!foot_config_valid(cfg)) return FOOT_HAL_BAD_ARG;
  uint8_t page[FOOT_CONFIG_PAGE_BYTES];
  foot_config_page target;
  uint32_t addr = prepare(cfg, page, &target);
  foot_hal_status hs = foot_hal_flash_erase_page(addr);
  if (hs == FOOT_HAL_OK) hs = foot_hal_flash_program(addr, page, sizeof page);
  if (hs == FOOT_HAL_OK) hs = read_back(addr, page);
  if (hs == FOOT_HAL_OK && written != NULL) *written = target;
  return hs;
}

foot_hal_status foot_config_save_start(foot_config_save_job *job, const foot_config *cfg) {
  if (!foot_config_valid(cfg)) return FOOT_HAL_BAD_ARG;
  memset(job, 0, sizeof *job);
  uint32_t addr = prepare(cfg, job->page, &job->target);
  foot_hal_status hs = foot_hal_flash_erase_start(addr);
  if (hs != FOOT_HAL_OK) return hs;
  job->active = job->erasing = true;
  return FOOT_HAL_OK;
}

foot_hal_status foot_config_save_step(foot_config_save_job *job, foot_config_page *written) {
  if (!job->active) return FOOT_HAL_BAD_ARG;
  uint32_t addr = page_addr[job->target];
  foot_hal_status hs = FOOT_HAL_OK;
  if (job->erasing) {
    hs = foot_hal_flash_poll();
    if (hs == FOOT_HAL_BUSY) return hs;
    job->erasing = false;
  } else {
    uint32_t n = FOOT_CONFIG_PAGE_BYTES - job->programmed;
    if (n > FOOT_CONFIG_PROGRAM_BYTES_PER_STEP) n = FOOT_CONFIG_PROGRAM_BYTES_PER_STEP;
    hs = foot_hal_flash_program(addr + job->programmed, job->page + job->programmed, n);
    job->programmed += (uint16_t)n;
    if (hs == FOOT_HAL_OK && job->programmed == FOOT_CONFIG_PAGE_BYTES) {
      hs = read_back(addr, job->page);
      job->active = false;
      if (hs == FOOT_HAL_OK && written != NULL) *written = job->target;
      return hs;
    }
  }
  if (hs != FOOT_HAL_OK) job->active = false;
  return hs == FOOT_HAL_OK ? FOOT_HAL_BUSY : hs;
}
