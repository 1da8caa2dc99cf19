/* MPU-9250 on SPI (mode 3): reset/identify/configure state machine, 1 kHz burst reads,
 * register health checks, stuck-sample detection and fault counters. One instance per IMU.
 * Every call does at most one bounded SPI step so a 1 ms tick never stalls. */
#ifndef FOOT_MPU9250_H
#define FOOT_MPU9250_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/hal.h"
#include "sf/protocol.h"

/* Register map (MPU-9250 register map rev 1.6) of what the driver touches. */
#define MPU9250_SMPLRT_DIV 0x19u
#define MPU9250_CONFIG 0x1Au
#define MPU9250_GYRO_CONFIG 0x1Bu
#define MPU9250_ACCEL_CONFIG 0x1Cu
#define MPU9250_ACCEL_CONFIG2 0x1Du
#define MPU9250_ACCEL_XOUT_H 0x3Bu
#define MPU9250_USER_CTRL 0x6Au
#define MPU9250_PWR_MGMT_1 0x6Bu
#define MPU9250_PWR_MGMT_2 0x6Cu
#define MPU9250_WHO_AM_I 0x75u
#define MPU9250_READ 0x80u
#define MPU9250_H_RESET 0x80u
#define MPU9250_ID 0x71u
#define MPU9255_ID 0x73u
#define MPU9250_BURST_BYTES 14u /* accel xyz, temp, gyro xyz; big-endian int16 */

/* Scale factors at +-16 g and +-2000 dps: the protocol description's (RawImu carries these
 * words, so its DBC scales derive from the same two numbers). */
#define MPU9250_ACCEL_LSB_PER_G ((float)SF_IMU_ACCEL_LSB_PER_G)
#define MPU9250_GYRO_LSB_PER_DPS ((float)SF_IMU_GYRO_LSB_PER_DPS)
#define MPU9250_TEMP_LSB_PER_C 333.87f
#define MPU9250_TEMP_OFFSET_C 21.0f

/* Ticks (ms) the driver waits after H_RESET before talking to the chip again. */
#define MPU9250_RESET_WAIT_TICKS 100u
/* Consecutive byte-identical bursts treated as a stuck sensor (a live MEMS sensor at
 * 16-bit resolution never repeats all seven words; one repeat can be a read that came
 * before the next 1 kHz sample, so the limit is well above that). */
#define MPU9250_STUCK_LIMIT 20u
/* Ticks between register health checks (one register re-read per check). */
#define MPU9250_HEALTH_PERIOD_TICKS 100u

typedef enum {
  MPU9250_RESET = 0,
  MPU9250_WAIT_RESET,
  MPU9250_CONFIGURE,
  MPU9250_RUNNING,
} foot_mpu9250_state;

typedef enum {
  MPU9250_FAULT_NONE = 0,
  MPU9250_FAULT_SPI,      /* the HAL transfer failed */
  MPU9250_FAULT_WHO_AM_I, /* identity not 0x71/0x73 */
  MPU9250_FAULT_READBACK, /* a config register read back different from what was written */
  MPU9250_FAULT_STUCK,    /* identical bursts */
  MPU9250_FAULT_HEALTH,   /* periodic re-read found a register changed */
} foot_mpu9250_fault;

typedef struct {
  int16_t accel_raw[3], gyro_raw[3], temp_raw;
  float accel_g[3];    /* specific force in the IMU frame, g */
  float gyro_radps[3]; /* angular rate in the IMU frame, rad/s */
  float temp_c;
} foot_imu_sample;

typedef struct {
  uint32_t faults; /* every fault event, any kind */
  uint32_t spi_errors, id_errors, readback_errors, stuck_events, health_errors;
  uint32_t duplicates; /* single repeated bursts (not yet a fault) */
  uint32_t reinits;    /* re-initialisations after a fault */
} foot_mpu9250_counters;

typedef struct {
  foot_spi_device dev;
  foot_mpu9250_state state;
  foot_mpu9250_fault last_fault;
  uint32_t wait_ticks;
  uint8_t config_step;
  uint8_t who_am_i;
  uint8_t health_index;
  uint32_t health_ticks;
  uint16_t duplicate_run;
  bool have_last;
  bool slow_allowed; /* this tick may carry a 664 kHz health-check read */
  bool used_slow;    /* the last step did a slow-clock transfer */
  uint8_t last_burst[MPU9250_BURST_BYTES];
  uint8_t rx[1u + MPU9250_BURST_BYTES]; /* the burst being read (address byte + data) */
  foot_mpu9250_counters counters;
} foot_mpu9250;

void foot_mpu9250_init(foot_mpu9250 *imu, foot_spi_device dev);
/* One 1 ms step in two halves, so the sample burst can shift while the CPU does other work:
 * begin() runs the step (bring-up, health check) and, when streaming, only starts the burst
 * (foot_hal_spi_start) and returns true; end() then completes it (true: *out is a fresh
 * sample, written only then). begin() false: the step is done, no sample this tick. A due
 * health check (a 664 kHz read, ~24 us) is held back while slow_allowed is false, so the
 * caller can keep it off its busiest ticks. */
bool foot_mpu9250_begin(foot_mpu9250 *imu, bool slow_allowed);
bool foot_mpu9250_end(foot_mpu9250 *imu, foot_imu_sample *out);
/* Streaming and healthy. */
bool foot_mpu9250_ok(const foot_mpu9250 *imu);
/* Converts a 14-byte burst (ACCEL_XOUT_H..GYRO_ZOUT_L) to a sample. */
void foot_mpu9250_decode(const uint8_t burst[MPU9250_BURST_BYTES], foot_imu_sample *out);

#endif
