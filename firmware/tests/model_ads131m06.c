#include "model_ads131m06.h"

#include <string.h>

static void reset(ads_model *m) {
  memset(m->regs, 0, sizeof m->regs);
  m->regs[ADS131M06_REG_ID] = m->id;
  m->regs[ADS131M06_REG_MODE] = 0x0510u;
  m->regs[ADS131M06_REG_CLOCK] = 0x3F0Eu;
  m->pending_response = m->reset_ack;
  m->pending_status = false;
  m->input_crc_error = false;
  m->new_data = false;
  m->resets++;
}

static uint16_t status_word(ads_model *m) {
  uint16_t mode = m->regs[ADS131M06_REG_MODE];
  uint16_t s = (uint16_t)(mode & 0x0700u); /* RESET flag and WLENGTH mirror MODE */
  if (m->input_crc_error) s |= ADS131M06_STATUS_CRC_ERR;
  if (m->new_data) s |= ADS131M06_STATUS_DRDY_ALL;
  return s;
}

static void put16(uint8_t *w, uint16_t v) {
  w[0] = (uint8_t)(v >> 8);
  w[1] = (uint8_t)v;
  w[2] = 0;
}

static void on_select(void *ctx, bool selected) {
  ads_model *m = ctx;
  if (selected) {
    m->index = 0;
    memset(m->rx, 0, sizeof m->rx);
    put16(m->tx, m->pending_status ? status_word(m) : m->pending_response);
    if (m->pending_status) m->input_crc_error = false; /* reported once */
    m->pending_status = false;
    for (uint32_t ch = 0; ch < ADS131M06_CHANNELS; ++ch) {
      uint32_t u = (uint32_t)m->truth_code[ch] & 0xFFFFFFu;
      uint8_t *w = m->tx + 3u * (ch + 1u);
      w[0] = (uint8_t)(u >> 16);
      w[1] = (uint8_t)(u >> 8);
      w[2] = (uint8_t)u;
    }
    uint16_t crc = foot_ads131m06_crc(m->tx, ADS131M06_FRAME_BYTES - 3u);
    if (m->corrupt_output_frames > 0u) {
      m->corrupt_output_frames--;
      crc ^= 0x0100u;
    }
    put16(m->tx + ADS131M06_FRAME_BYTES - 3u, crc);
    m->new_data = false;
    foot_native_set_pin(FOOT_PIN_ADC_DRDY, true); /* data read: DRDY returns high */
    return;
  }
  uint16_t cmd = (uint16_t)((m->rx[0] << 8) | m->rx[1]);
  bool is_wreg = (cmd & 0xE000u) == 0x6000u;
  uint32_t covered = is_wreg ? 6u : 3u;
  if ((m->regs[ADS131M06_REG_MODE] & 0x1000u) != 0u) { /* RX_CRC_EN */
    uint16_t sent = (uint16_t)((m->rx[covered] << 8) | m->rx[covered + 1u]);
    bool bad = sent != foot_ads131m06_crc(m->rx, covered);
    if (bad) m->input_crc_errors++;
    if (bad || m->reject_input_crc) {
      m->input_crc_error = true;
      m->pending_status = true;
      return;
    }
  }
  uint8_t addr = (uint8_t)((cmd >> 7) & 0x3Fu);
  if (cmd == ADS131M06_CMD_RESET) {
    reset(m);
  } else if ((cmd & 0xE000u) == 0xA000u) {
    m->pending_response = m->regs[addr];
  } else if (is_wreg) {
    if (!m->ignore_writes && addr != ADS131M06_REG_ID && addr != ADS131M06_REG_STATUS) {
      m->regs[addr] = (uint16_t)((m->rx[3] << 8) | m->rx[4]);
    }
    m->pending_response = ADS131M06_WREG_ACK(addr);
  } else {
    m->pending_status = true;
  }
}

static uint8_t on_exchange(void *ctx, uint8_t mosi, foot_spi_speed speed) {
  (void)speed;
  ads_model *m = ctx;
  uint8_t miso = m->index < ADS131M06_FRAME_BYTES ? m->tx[m->index] : 0u;
  if (m->index < ADS131M06_FRAME_BYTES) m->rx[m->index] = mosi;
  m->index++;
  return miso;
}

void ads_model_init(ads_model *m, uint32_t seed) {
  memset(m, 0, sizeof *m);
  m->id = 0x2603u;
  m->reset_ack = ADS131M06_RESET_ACK;
  m->seed = seed;
  reset(m);
  m->resets = 0;
}

void ads_model_attach(ads_model *m) {
  foot_native_spi_model model = {on_select, on_exchange, m};
  foot_native_attach_spi(FOOT_SPI_ADC, &model);
}

void ads_model_tick(ads_model *m) {
  if (!foot_native_pin(FOOT_PIN_ADC_SYNC_RESET)) {
    reset(m);
    foot_native_set_pin(FOOT_PIN_ADC_DRDY, true);
    return;
  }
  if (m->no_drdy) return;
  if (!m->stuck) {
    for (uint32_t ch = 0; ch < ADS131M06_CHANNELS; ++ch) {
      m->seed = m->seed * 1664525u + 1013904223u;
      int32_t noise = (int32_t)((m->seed >> 16) % 41u) - 20; /* +-20 LSB */
      m->truth_code[ch] = m->base_code[ch] + noise;
    }
  }
  m->new_data = true;
  foot_native_set_pin(FOOT_PIN_ADC_DRDY, false);
}
