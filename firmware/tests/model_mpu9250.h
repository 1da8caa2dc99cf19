/* Register-level MPU-9250 model for native tests: SPI framing (address byte with the read
 * bit, auto-increment), H_RESET, WHO_AM_I, data registers filled from a truth value plus
 * deterministic noise, and fault injection (wrong identity, stuck data, ignored writes). */
#ifndef MODEL_MPU9250_H
#define MODEL_MPU9250_H

#include <stdbool.h>
#include <stdint.h>

#include "foot_native.h"

typedef struct {
  uint8_t regs[128];
  uint8_t who_am_i;
  bool ignore_writes[128]; /* register keeps its value: read-back mismatch */
  bool stuck;              /* data registers stop updating */
  bool selected;
  int byte_index;
  uint8_t addr;
  bool reading;
  uint32_t slow_violations; /* config register accessed at the fast clock */
  uint32_t resets;
  float accel_g[3], gyro_dps[3], temp_c; /* truth */
  uint32_t seed;
  int noise_lsb;
} mpu_model;

void mpu_model_init(mpu_model *m, uint8_t who_am_i, uint32_t seed);
void mpu_model_attach(mpu_model *m, foot_spi_device dev);
/* Produces one 1 kHz sample from the truth (unless stuck). */
void mpu_model_sample(mpu_model *m);
/* Power-on / H_RESET register defaults. */
void mpu_model_reset_regs(mpu_model *m);

#endif
