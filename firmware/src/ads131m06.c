#include "foot/ads131m06.h"

#include <string.h>

typedef struct {
  bool write;
  uint8_t reg;
  uint16_t value; /* written, or expected on read */
  uint16_t mask;  /* bits compared on read */
} config_step;

/* Writes first (each acknowledged), then every register read back. */
static const config_step steps[] = {
    {true, ADS131M06_REG_MODE, ADS131M06_MODE_VALUE, 0xFFFFu},
    {true, ADS131M06_REG_CLOCK, ADS131M06_CLOCK_VALUE, 0xFFFFu},
    {true, ADS131M06_REG_GAIN1, 0x0000u, 0xFFFFu},
    {true, ADS131M06_REG_GAIN2, 0x0000u, 0xFFFFu},
    {false, ADS131M06_REG_ID, ADS131M06_ID_VALUE, ADS131M06_ID_MASK},
    {false, ADS131M06_REG_MODE, ADS131M06_MODE_VALUE, 0xFFFFu},
    {false, ADS131M06_REG_CLOCK, ADS131M06_CLOCK_VALUE, 0xFFFFu},
    {false, ADS131M06_REG_GAIN1, 0x0000u, 0xFFFFu},
    {false, ADS131M06_REG_GAIN2, 0x0000u, 0xFFFFu},
};
#define STEP_COUNT (sizeof steps / sizeof steps[0])

/* The frame CRC is the protocol's CRC-16/CCITT-FALSE (on the MCU's CRC unit). */
uint16_t foot_ads131m06_crc(const uint8_t *bytes, uint32_t len) { return foot_hal_crc16_ccitt(0xFFFFu, bytes, len); }

static void put_word16(uint8_t *w, uint16_t v) {
  w[0] = (uint8_t)(v >> 8);
  w[1] = (uint8_t)v;
  w[2] = 0u;
}

void foot_ads131m06_build_frame(uint16_t cmd, const uint16_t *data, uint32_t data_words,
                                uint8_t frame[ADS131M06_FRAME_BYTES]) {
  memset(frame, 0, ADS131M06_FRAME_BYTES);
  put_word16(frame, cmd);
  for (uint32_t i = 0; i < data_words; ++i) put_word16(frame + 3u * (i + 1u), data[i]);
  uint32_t covered = 3u * (data_words + 1u);
  put_word16(frame + covered, foot_ads131m06_crc(frame, covered));
}

void foot_ads131m06_begin(foot_ads131m06 *adc) {
  if (adc->state != ADS131M06_RUNNING || adc->pending || foot_hal_gpio_read(adc->drdy)) return;
  adc->pending = foot_hal_spi_start(adc->dev, FOOT_SPI_FAST, adc->tx, adc->rx, ADS131M06_FRAME_BYTES) == FOOT_HAL_OK;
}

void foot_ads131m06_init(foot_ads131m06 *adc, foot_spi_device dev, foot_pin drdy, foot_pin sync_reset) {
  memset(adc, 0, sizeof *adc);
  adc->dev = dev;
  adc->drdy = drdy;
  adc->sync_reset = sync_reset;
  adc->state = ADS131M06_PULSE_RESET;
  /* The streaming frame never changes: built once, not every tick. */
  foot_ads131m06_build_frame(ADS131M06_CMD_NULL, NULL, 0u, adc->tx);
}

bool foot_ads131m06_ok(const foot_ads131m06 *adc) { return adc->state == ADS131M06_RUNNING; }

static void fault(foot_ads131m06 *adc, foot_ads131m06_fault f) {
  adc->last_fault = f;
  adc->counters.faults++;
  adc->counters.reinits++;
  switch (f) {
    case ADS131M06_FAULT_SPI: adc->counters.spi_errors++; break;
    case ADS131M06_FAULT_RESET_ACK: adc->counters.reset_ack_errors++; break;
    case ADS131M06_FAULT_ID: adc->counters.id_errors++; break;
    case ADS131M06_FAULT_READBACK: adc->counters.readback_errors++; break;
    case ADS131M06_FAULT_STUCK: adc->counters.stuck_events++; break;
    case ADS131M06_FAULT_DRDY: adc->counters.drdy_timeouts++; break;
    case ADS131M06_FAULT_CRC:
    case ADS131M06_FAULT_STATUS:
    case ADS131M06_FAULT_NONE: break;
  }
  adc->state = ADS131M06_PULSE_RESET;
}

typedef enum { XFER_OK, XFER_SPI, XFER_CRC } xfer_result;

/* Output CRC check of a received frame; *response is the device's answer to the previous
 * frame's command. */
static xfer_result check_frame(foot_hal_status spi, const uint8_t rx[ADS131M06_FRAME_BYTES], uint16_t *response) {
  if (spi != FOOT_HAL_OK) return XFER_SPI;
  const uint32_t body = ADS131M06_FRAME_BYTES - ADS131M06_WORD_BYTES;
  uint16_t got = (uint16_t)((rx[body] << 8) | rx[body + 1u]);
  *response = (uint16_t)((rx[0] << 8) | rx[1]);
  return got == foot_ads131m06_crc(rx, body) ? XFER_OK : XFER_CRC;
}

/* One full frame, blocking. */
static xfer_result transfer(const foot_ads131m06 *adc, uint16_t cmd, const uint16_t *data, uint32_t words,
                            uint8_t rx[ADS131M06_FRAME_BYTES], uint16_t *response) {
  uint8_t tx[ADS131M06_FRAME_BYTES];
  foot_ads131m06_build_frame(cmd, data, words, tx);
  foot_hal_status st = foot_hal_spi_transfer(adc->dev, FOOT_SPI_FAST, tx, rx, ADS131M06_FRAME_BYTES);
  return check_frame(st, rx, response);
}

static bool check_xfer(foot_ads131m06 *adc, xfer_result r) {
  if (r == XFER_SPI) {
    fault(adc, ADS131M06_FAULT_SPI);
    return false;
  }
  if (r == XFER_CRC) {
    adc->counters.crc_errors++;
    /* During bring-up a corrupted answer cannot be trusted: start over. */
    fault(adc, ADS131M06_FAULT_CRC);
    return false;
  }
  return true;
}

static void configure_step(foot_ads131m06 *adc) {
  const config_step *s = &steps[adc->step];
  uint8_t rx[ADS131M06_FRAME_BYTES];
  uint16_t response = 0;
  xfer_result r = s->write ? transfer(adc, ADS131M06_CMD_WREG(s->reg), &s->value, 1u, rx, &response)
                           : transfer(adc, ADS131M06_CMD_RREG(s->reg), NULL, 0u, rx, &response);
  if (!check_xfer(adc, r)) return;
  /* The answer to a command arrives in the next frame: clock a NULL to get it. */
  if (!check_xfer(adc, transfer(adc, ADS131M06_CMD_NULL, NULL, 0u, rx, &response))) return;
  if (s->write) {
    if (response != ADS131M06_WREG_ACK(s->reg)) return fault(adc, ADS131M06_FAULT_READBACK);
  } else if ((response & s->mask) != s->value) {
    return fault(adc, s->reg == ADS131M06_REG_ID ? ADS131M06_FAULT_ID : ADS131M06_FAULT_READBACK);
  } else if (s->reg == ADS131M06_REG_ID) {
    adc->id = response;
  }
  if (++adc->step == STEP_COUNT) {
    adc->state = ADS131M06_RUNNING;
    adc->crc_run = adc->stuck_run = adc->drdy_idle_ticks = 0;
    adc->have_last = false;
  }
}

static bool process_conversion(foot_ads131m06 *adc, xfer_result r, const uint8_t *rx, uint16_t status,
                               foot_adc_sample *out) {
  if (r == XFER_SPI) {
    fault(adc, ADS131M06_FAULT_SPI);
    return false;
  }
  if (r == XFER_CRC) {
    /* A single bad frame is dropped; a run of them means the link is broken. */
    adc->counters.crc_errors++;
    if (++adc->crc_run >= ADS131M06_CRC_FAULT_LIMIT) fault(adc, ADS131M06_FAULT_CRC);
    return false;
  }
  adc->crc_run = 0;
  if ((status & ADS131M06_STATUS_CRC_ERR) != 0u) adc->counters.status_errors++;
  if ((status & ADS131M06_STATUS_RESET) != 0u ||
      (status & ADS131M06_STATUS_WLENGTH_MASK) != ADS131M06_STATUS_WLENGTH_24) {
    fault(adc, ADS131M06_FAULT_STATUS);
    return false;
  }
  if ((status & ADS131M06_STATUS_DRDY_ALL) != ADS131M06_STATUS_DRDY_ALL) return false;
  int32_t code[ADS131M06_CHANNELS];
  for (uint32_t ch = 0; ch < ADS131M06_CHANNELS; ++ch) {
    const uint8_t *w = rx + ADS131M06_WORD_BYTES * (ch + 1u);
    uint32_t u = ((uint32_t)w[0] << 16) | ((uint32_t)w[1] << 8) | w[2];
    code[ch] = (int32_t)(u ^ 0x800000u) - 0x800000; /* sign-extend 24 bit */
  }
  if (adc->have_last && memcmp(code, adc->last_code, sizeof code) == 0) {
    if (++adc->stuck_run >= ADS131M06_STUCK_LIMIT) fault(adc, ADS131M06_FAULT_STUCK);
    return false;
  }
  adc->stuck_run = 0;
  memcpy(adc->last_code, code, sizeof code);
  adc->have_last = true;
  for (uint32_t ch = 0; ch < ADS131M06_CHANNELS; ++ch) {
    out->code[ch] = code[ch];
    out->norm[ch] = (float)code[ch] * (1.0f / 8388608.0f);
  }
  out->status = status;
  return true;
}

bool foot_ads131m06_end(foot_ads131m06 *adc, foot_adc_sample *out) {
  uint8_t rx[ADS131M06_FRAME_BYTES];
  uint16_t response = 0;
  switch (adc->state) {
    case ADS131M06_PULSE_RESET:
      /* SYNC/RESET low for a whole tick: >> 2048 CLKIN periods (250 us) resets the chip. */
      foot_hal_gpio_write(adc->sync_reset, false);
      adc->step = 0;
      adc->tries = 0;
      adc->state = ADS131M06_RELEASE_RESET;
      return false;
    case ADS131M06_RELEASE_RESET:
      foot_hal_gpio_write(adc->sync_reset, true);
      adc->state = ADS131M06_CHECK_RESET;
      return false;
    case ADS131M06_CHECK_RESET: {
      xfer_result r = transfer(adc, ADS131M06_CMD_NULL, NULL, 0u, rx, &response);
      if (r == XFER_OK && response == ADS131M06_RESET_ACK) {
        adc->state = ADS131M06_CONFIGURE;
      } else if (r == XFER_SPI) {
        fault(adc, ADS131M06_FAULT_SPI);
      } else if (++adc->tries >= ADS131M06_RESET_ACK_TRIES) {
        fault(adc, ADS131M06_FAULT_RESET_ACK);
      }
      return false;
    }
    case ADS131M06_CONFIGURE: configure_step(adc); return false;
    case ADS131M06_RUNNING: {
      if (adc->pending) { /* started by foot_ads131m06_begin() */
        adc->pending = false;
        adc->drdy_idle_ticks = 0;
        xfer_result r = check_frame(foot_hal_spi_wait(adc->dev), adc->rx, &response);
        return process_conversion(adc, r, adc->rx, response, out);
      }
      if (foot_hal_gpio_read(adc->drdy)) { /* high: no new conversion */
        if (++adc->drdy_idle_ticks >= ADS131M06_DRDY_TIMEOUT_TICKS) fault(adc, ADS131M06_FAULT_DRDY);
        return false;
      }
      adc->drdy_idle_ticks = 0;
      xfer_result r = transfer(adc, ADS131M06_CMD_NULL, NULL, 0u, rx, &response);
      return process_conversion(adc, r, rx, response, out);
    }
  }
  return false;
}
