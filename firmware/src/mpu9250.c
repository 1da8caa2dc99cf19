#include "foot/mpu9250.h"

#include <string.h>

typedef struct {
  uint8_t reg, value;
} reg_value;

/* Written in this order, each read back before the next. PWR_MGMT_1 first: auto-select
 * the PLL clock; USER_CTRL second: I2C_IF_DIS puts the interface in SPI-only mode.
 * DLPF_CFG = 1 (184 Hz) with SMPLRT_DIV = 0 gives 1 kHz gyro output; A_DLPFCFG = 1 (184 Hz,
 * 1 kHz) with ACCEL_FCHOICE_B = 0; FS_SEL = 3: +-2000 dps and +-16 g. */
static const reg_value config_table[] = {
    {MPU9250_PWR_MGMT_1, 0x01u},   {MPU9250_USER_CTRL, 0x10u},     {MPU9250_PWR_MGMT_2, 0x00u},
    {MPU9250_CONFIG, 0x01u},       {MPU9250_SMPLRT_DIV, 0x00u},    {MPU9250_GYRO_CONFIG, 0x18u},
    {MPU9250_ACCEL_CONFIG, 0x18u}, {MPU9250_ACCEL_CONFIG2, 0x01u},
};
#define CONFIG_COUNT (sizeof config_table / sizeof config_table[0])
/* Identify the part before writing anything to it. */
#define WHO_AM_I_STEP 0u

void foot_mpu9250_init(foot_mpu9250 *imu, foot_spi_device dev) {
  memset(imu, 0, sizeof *imu);
  imu->dev = dev;
  imu->state = MPU9250_RESET;
}

bool foot_mpu9250_ok(const foot_mpu9250 *imu) { return imu->state == MPU9250_RUNNING; }

static bool write_reg(foot_mpu9250 *imu, uint8_t reg, uint8_t value) {
  uint8_t tx[2] = {reg, value};
  return foot_hal_spi_transfer(imu->dev, FOOT_SPI_SLOW, tx, NULL, 2) == FOOT_HAL_OK;
}

static bool read_reg(foot_mpu9250 *imu, uint8_t reg, uint8_t *value) {
  uint8_t tx[2] = {(uint8_t)(reg | MPU9250_READ), 0}, rx[2];
  if (foot_hal_spi_transfer(imu->dev, FOOT_SPI_SLOW, tx, rx, 2) != FOOT_HAL_OK) return false;
  *value = rx[1];
  return true;
}

static void fault(foot_mpu9250 *imu, foot_mpu9250_fault f) {
  imu->last_fault = f;
  imu->counters.faults++;
  switch (f) {
    case MPU9250_FAULT_SPI: imu->counters.spi_errors++; break;
    case MPU9250_FAULT_WHO_AM_I: imu->counters.id_errors++; break;
    case MPU9250_FAULT_READBACK: imu->counters.readback_errors++; break;
    case MPU9250_FAULT_STUCK: imu->counters.stuck_events++; break;
    case MPU9250_FAULT_HEALTH: imu->counters.health_errors++; break;
    case MPU9250_FAULT_NONE: break;
  }
  imu->state = MPU9250_RESET;
  imu->counters.reinits++;
}

static void configure_step(foot_mpu9250 *imu) {
  if (imu->config_step == WHO_AM_I_STEP && imu->who_am_i == 0u) {
    uint8_t id;
    if (!read_reg(imu, MPU9250_WHO_AM_I, &id)) return fault(imu, MPU9250_FAULT_SPI);
    if (id != MPU9250_ID && id != MPU9255_ID) return fault(imu, MPU9250_FAULT_WHO_AM_I);
    imu->who_am_i = id;
    return;
  }
  const reg_value *rv = &config_table[imu->config_step];
  uint8_t back;
  if (!write_reg(imu, rv->reg, rv->value) || !read_reg(imu, rv->reg, &back)) {
    return fault(imu, MPU9250_FAULT_SPI);
  }
  if (back != rv->value) return fault(imu, MPU9250_FAULT_READBACK);
  if (++imu->config_step == CONFIG_COUNT) {
    imu->state = MPU9250_RUNNING;
    /* The two IMUs come up on the same tick; offset their slow-clock health reads by half
     * a period so no tick carries both. */
    imu->health_ticks = (uint32_t)imu->dev * (MPU9250_HEALTH_PERIOD_TICKS / 2u);
    imu->health_index = 0;
    imu->duplicate_run = 0;
    imu->have_last = false;
  }
}

/* Re-reads one register per period, rotating through WHO_AM_I and the config table: a
 * sensor that browned out and reset itself comes back with default registers. */
static bool health_check(foot_mpu9250 *imu) {
  if (imu->health_ticks < MPU9250_HEALTH_PERIOD_TICKS) imu->health_ticks++;
  /* A due check waits for a tick the caller marked as free for slow transfers. */
  if (imu->health_ticks < MPU9250_HEALTH_PERIOD_TICKS || !imu->slow_allowed) return true;
  imu->health_ticks = 0;
  imu->used_slow = true;
  uint8_t reg, expect, got;
  if (imu->health_index == CONFIG_COUNT) {
    reg = MPU9250_WHO_AM_I;
    expect = imu->who_am_i;
    imu->health_index = 0;
  } else {
    reg = config_table[imu->health_index].reg;
    expect = config_table[imu->health_index].value;
    imu->health_index++;
  }
  if (!read_reg(imu, reg, &got)) {
    fault(imu, MPU9250_FAULT_SPI);
    return false;
  }
  if (got != expect) {
    fault(imu, MPU9250_FAULT_HEALTH);
    return false;
  }
  return true;
}

void foot_mpu9250_decode(const uint8_t b[MPU9250_BURST_BYTES], foot_imu_sample *out) {
  int16_t w[7];
  for (int i = 0; i < 7; ++i) w[i] = (int16_t)(uint16_t)((b[2 * i] << 8) | b[2 * i + 1]);
  const float gyro_scale = (3.14159265358979f / 180.0f) / MPU9250_GYRO_LSB_PER_DPS;
  for (int i = 0; i < 3; ++i) {
    out->accel_raw[i] = w[i];
    out->gyro_raw[i] = w[4 + i];
    out->accel_g[i] = (float)w[i] / MPU9250_ACCEL_LSB_PER_G;
    out->gyro_radps[i] = (float)w[4 + i] * gyro_scale;
  }
  out->temp_raw = w[3];
  out->temp_c = (float)w[3] * (1.0f / MPU9250_TEMP_LSB_PER_C) + MPU9250_TEMP_OFFSET_C;
}

/* The burst's MOSI bytes: the register address, then don't-care zeros. */
static const uint8_t burst_tx[1u + MPU9250_BURST_BYTES] = {MPU9250_ACCEL_XOUT_H | MPU9250_READ};

static bool start_sample(foot_mpu9250 *imu) {
  if (foot_hal_spi_start(imu->dev, FOOT_SPI_FAST, burst_tx, imu->rx, sizeof imu->rx) != FOOT_HAL_OK) {
    fault(imu, MPU9250_FAULT_SPI);
    return false;
  }
  return true;
}

bool foot_mpu9250_end(foot_mpu9250 *imu, foot_imu_sample *out) {
  if (foot_hal_spi_wait(imu->dev) != FOOT_HAL_OK) {
    fault(imu, MPU9250_FAULT_SPI);
    return false;
  }
  const uint8_t *burst = imu->rx + 1;
  if (imu->have_last && memcmp(burst, imu->last_burst, MPU9250_BURST_BYTES) == 0) {
    imu->counters.duplicates++;
    if (++imu->duplicate_run >= MPU9250_STUCK_LIMIT) fault(imu, MPU9250_FAULT_STUCK);
    return false;
  }
  imu->duplicate_run = 0;
  memcpy(imu->last_burst, burst, MPU9250_BURST_BYTES);
  imu->have_last = true;
  foot_mpu9250_decode(burst, out);
  return true;
}

bool foot_mpu9250_begin(foot_mpu9250 *imu, bool slow_allowed) {
  imu->slow_allowed = slow_allowed;
  imu->used_slow = false;
  switch (imu->state) {
    case MPU9250_RESET:
      imu->config_step = 0;
      imu->who_am_i = 0;
      if (!write_reg(imu, MPU9250_PWR_MGMT_1, MPU9250_H_RESET)) {
        /* Count the failure but keep retrying the reset every tick. */
        imu->last_fault = MPU9250_FAULT_SPI;
        imu->counters.faults++;
        imu->counters.spi_errors++;
        return false;
      }
      imu->wait_ticks = MPU9250_RESET_WAIT_TICKS;
      imu->state = MPU9250_WAIT_RESET;
      return false;
    case MPU9250_WAIT_RESET:
      if (--imu->wait_ticks == 0u) imu->state = MPU9250_CONFIGURE;
      return false;
    case MPU9250_CONFIGURE:
      /* Bring-up is all slow-clock traffic; it is not deferred (the sensor is not usable
       * until it is done). */
      imu->used_slow = true;
      configure_step(imu);
      return false;
    case MPU9250_RUNNING:
      if (!health_check(imu)) return false;
      return start_sample(imu);
  }
  return false;
}
