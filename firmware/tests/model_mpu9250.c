#include "model_mpu9250.h"

#include <math.h>
#include <string.h>

#include "foot/mpu9250.h"

void mpu_model_reset_regs(mpu_model *m) {
  memset(m->regs, 0, sizeof m->regs);
  m->regs[MPU9250_PWR_MGMT_1] = 0x01u;
  m->regs[MPU9250_WHO_AM_I] = m->who_am_i;
  m->resets++;
}

static void on_select(void *ctx, bool selected) {
  mpu_model *m = ctx;
  m->selected = selected;
  m->byte_index = 0;
}

static bool is_data_reg(uint8_t addr) { return addr >= 0x3Bu && addr <= 0x48u; }

static uint8_t on_exchange(void *ctx, uint8_t mosi, foot_spi_speed speed) {
  mpu_model *m = ctx;
  if (m->byte_index++ == 0) {
    m->addr = mosi & 0x7Fu;
    m->reading = (mosi & 0x80u) != 0u;
    if (speed == FOOT_SPI_FAST && !is_data_reg(m->addr)) m->slow_violations++;
    return 0u;
  }
  uint8_t addr = m->addr;
  m->addr = (uint8_t)((m->addr + 1u) & 0x7Fu);
  if (m->reading) return m->regs[addr];
  if (addr == MPU9250_PWR_MGMT_1 && (mosi & MPU9250_H_RESET) != 0u) {
    mpu_model_reset_regs(m);
  } else if (!m->ignore_writes[addr] && addr != MPU9250_WHO_AM_I) {
    m->regs[addr] = mosi;
  }
  return 0u;
}

void mpu_model_init(mpu_model *m, uint8_t who_am_i, uint32_t seed) {
  memset(m, 0, sizeof *m);
  m->who_am_i = who_am_i;
  m->seed = seed;
  m->noise_lsb = 2;
  m->temp_c = 30.0f;
  m->accel_g[2] = 1.0f;
  mpu_model_reset_regs(m);
  m->resets = 0;
}

void mpu_model_attach(mpu_model *m, foot_spi_device dev) {
  foot_native_spi_model model = {on_select, on_exchange, m};
  foot_native_attach_spi(dev, &model);
}

static int noise(mpu_model *m) {
  m->seed = m->seed * 1664525u + 1013904223u;
  int span = 2 * m->noise_lsb + 1;
  return (int)((m->seed >> 16) % (uint32_t)span) - m->noise_lsb;
}

static void put_word(mpu_model *m, uint8_t reg, double value) {
  double r = round(value);
  if (r > 32767.0) r = 32767.0;
  if (r < -32768.0) r = -32768.0;
  uint16_t u = (uint16_t)(int16_t)r;
  m->regs[reg] = (uint8_t)(u >> 8);
  m->regs[reg + 1] = (uint8_t)u;
}

void mpu_model_sample(mpu_model *m) {
  if (m->stuck) return;
  for (int i = 0; i < 3; ++i) {
    put_word(m, (uint8_t)(0x3B + 2 * i), (double)m->accel_g[i] * 2048.0 + noise(m));
    put_word(m, (uint8_t)(0x43 + 2 * i), (double)m->gyro_dps[i] * 16.4 + noise(m));
  }
  put_word(m, 0x41, ((double)m->temp_c - 21.0) * 333.87 + noise(m));
}
