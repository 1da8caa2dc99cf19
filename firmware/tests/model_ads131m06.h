/* Register/frame-level ADS131M06 model for native tests: 24-bit word frames, pipelined
 * responses, RESET acknowledge, input CRC checking when RX_CRC_EN is set, output CRC,
 * DRDY pin, SYNC/RESET pin, and fault injection. */
#ifndef MODEL_ADS131M06_H
#define MODEL_ADS131M06_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/ads131m06.h"
#include "foot_native.h"

typedef struct {
  uint16_t regs[64];
  uint16_t id;        /* value of the ID register after reset */
  uint16_t reset_ack; /* first response after reset */
  uint16_t pending_response;
  bool pending_status;  /* next response is STATUS, latched at frame start */
  bool input_crc_error; /* reported in the next STATUS */
  bool new_data;
  uint8_t rx[ADS131M06_FRAME_BYTES], tx[ADS131M06_FRAME_BYTES];
  uint32_t index;
  int32_t base_code[ADS131M06_CHANNELS];  /* set point of each channel */
  int32_t truth_code[ADS131M06_CHANNELS]; /* current conversion */
  uint32_t seed;
  bool stuck;                     /* conversions stop changing */
  uint32_t corrupt_output_frames; /* flip the output CRC of this many frames */
  bool reject_input_crc;          /* behave as if every input CRC were wrong */
  bool ignore_writes;
  bool no_drdy;              /* conversions stop altogether */
  uint32_t input_crc_errors; /* frames whose input CRC really was wrong */
  uint32_t resets;
} ads_model;

void ads_model_init(ads_model *m, uint32_t seed);
void ads_model_attach(ads_model *m);
/* One 1 ms tick: honours the SYNC/RESET pin, produces a conversion, drives DRDY. */
void ads_model_tick(ads_model *m);

#endif
