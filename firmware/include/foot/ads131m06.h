/* ADS131M06 6-channel 24-bit delta-sigma ADC on SPI (mode 1), 24-bit words.
 * Frame = response/command word, 6 channel words, CRC word (8 x 3 bytes). Output and input
 * CRC (RX_CRC_EN) are CRC-16/CCITT (poly 0x1021, init 0xFFFF) over every byte of the
 * preceding words of the frame, zero padding included.
 * Conversion rate: CLKIN 8.192 MHz -> fMOD 4.096 MHz, OSR 4096 -> 1 kHz (BOARD.md); the
 * 400 Hz force rate is the boxcar mean of the 2-3 conversions per foot-state frame. */
#ifndef FOOT_ADS131M06_H
#define FOOT_ADS131M06_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/hal.h"

#define ADS131M06_CHANNELS 6u
#define ADS131M06_WORD_BYTES 3u
#define ADS131M06_FRAME_BYTES ((ADS131M06_CHANNELS + 2u) * ADS131M06_WORD_BYTES)

/* Commands and register addresses (datasheet SBAS963). */
#define ADS131M06_CMD_NULL 0x0000u
#define ADS131M06_CMD_RESET 0x0011u
#define ADS131M06_CMD_RREG(addr) (0xA000u | ((uint16_t)(addr) << 7))
#define ADS131M06_CMD_WREG(addr) (0x6000u | ((uint16_t)(addr) << 7))
#define ADS131M06_WREG_ACK(addr) (0x4000u | ((uint16_t)(addr) << 7))
#define ADS131M06_RESET_ACK 0xFF26u
#define ADS131M06_REG_ID 0x00u
#define ADS131M06_REG_STATUS 0x01u
#define ADS131M06_REG_MODE 0x02u
#define ADS131M06_REG_CLOCK 0x03u
#define ADS131M06_REG_GAIN1 0x04u
#define ADS131M06_REG_GAIN2 0x05u
#define ADS131M06_ID_MASK 0xFF00u
#define ADS131M06_ID_VALUE 0x2600u
/* MODE: RX_CRC_EN(12) | WLENGTH = 01 (24 bit) | TIMEOUT(4); CRC_TYPE = 0 (CCITT); the
 * RESET flag (bit 10) is cleared by this write. */
#define ADS131M06_MODE_VALUE 0x1110u
/* CLOCK: all six channels on (13:8), OSR = 101 (4096, bits 4:2), PWR = 10 (high res). */
#define ADS131M06_CLOCK_VALUE 0x3F16u
#define ADS131M06_STATUS_CRC_ERR (1u << 12)
#define ADS131M06_STATUS_RESET (1u << 10)
#define ADS131M06_STATUS_WLENGTH_MASK (3u << 8)
#define ADS131M06_STATUS_WLENGTH_24 (1u << 8)
#define ADS131M06_STATUS_DRDY_ALL 0x3Fu

#define ADS131M06_STUCK_LIMIT 20u     /* identical 6-channel conversions in a row */
#define ADS131M06_CRC_FAULT_LIMIT 10u /* output CRC errors in a row */
#define ADS131M06_DRDY_TIMEOUT_TICKS 10u
#define ADS131M06_RESET_ACK_TRIES 5u

typedef enum {
  ADS131M06_PULSE_RESET = 0,
  ADS131M06_RELEASE_RESET,
  ADS131M06_CHECK_RESET,
  ADS131M06_CONFIGURE,
  ADS131M06_RUNNING,
} foot_ads131m06_state;

typedef enum {
  ADS131M06_FAULT_NONE = 0,
  ADS131M06_FAULT_SPI,
  ADS131M06_FAULT_RESET_ACK, /* no FF26 after reset: absent or wrong part */
  ADS131M06_FAULT_ID,
  ADS131M06_FAULT_READBACK, /* WREG not acknowledged or register reads back different */
  ADS131M06_FAULT_CRC,      /* output CRC failed ADS131M06_CRC_FAULT_LIMIT times in a row */
  ADS131M06_FAULT_STATUS,   /* STATUS shows a device reset or a wrong word length */
  ADS131M06_FAULT_STUCK,
  ADS131M06_FAULT_DRDY, /* DRDY did not come for ADS131M06_DRDY_TIMEOUT_TICKS */
} foot_ads131m06_fault;

typedef struct {
  int32_t code[ADS131M06_CHANNELS]; /* 24-bit two's complement, sign-extended */
  float norm[ADS131M06_CHANNELS];   /* code / 2^23 (full scale = 1.0 at gain 1) */
  uint16_t status;                  /* STATUS word that came with the conversion */
} foot_adc_sample;

typedef struct {
  uint32_t faults, spi_errors, reset_ack_errors, id_errors, readback_errors;
  uint32_t crc_errors;    /* output frames with a bad CRC (each) */
  uint32_t status_errors; /* STATUS with CRC_ERR (the chip rejected our input CRC) */
  uint32_t stuck_events, drdy_timeouts, reinits;
} foot_ads131m06_counters;

typedef struct {
  foot_spi_device dev; /* the SPI device the ADC is on */
  foot_pin drdy;       /* its DRDY output (input to the MCU, active low) */
  foot_pin sync_reset; /* its SYNC/RESET input (output of the MCU, active low) */
  foot_ads131m06_state state;
  foot_ads131m06_fault last_fault;
  uint8_t step;
  uint8_t tries;
  uint16_t id;
  uint16_t crc_run, stuck_run, drdy_idle_ticks;
  bool have_last;
  int32_t last_code[ADS131M06_CHANNELS];
  bool pending; /* a read started by foot_ads131m06_begin() */
  uint8_t tx[ADS131M06_FRAME_BYTES], rx[ADS131M06_FRAME_BYTES];
  foot_ads131m06_counters counters;
} foot_ads131m06;

void foot_ads131m06_init(foot_ads131m06 *adc, foot_spi_device dev, foot_pin drdy, foot_pin sync_reset);
/* One 1 ms step in two halves. begin(): when running and DRDY is low, starts the frame read
 * in the background (foot_hal_spi_start) so it shifts on its SPI while the caller reads the
 * IMUs on the other. end(): completes it, or steps the bring-up (reset pulse, reset
 * acknowledge, configuration), or reads a conversion whose DRDY came after begin(). True
 * when *out is fresh; *out is written only then (callers decode in place). */
void foot_ads131m06_begin(foot_ads131m06 *adc);
bool foot_ads131m06_end(foot_ads131m06 *adc, foot_adc_sample *out);
bool foot_ads131m06_ok(const foot_ads131m06 *adc);

/* Frame helpers (also used by the test model). */
uint16_t foot_ads131m06_crc(const uint8_t *bytes, uint32_t len);
/* Builds an input frame: command, optional data word, CRC word, zero words. */
void foot_ads131m06_build_frame(uint16_t cmd, const uint16_t *data, uint32_t data_words,
                                uint8_t frame[ADS131M06_FRAME_BYTES]);

#endif
