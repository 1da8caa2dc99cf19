/* The foot application: everything the 1 kHz super-loop does, independent of the port.
 * Per tick: received frames, both IMUs + their filters, the ADC on DRDY, the 400 Hz wrench
 * and contact update, FootState at StateRate_hz, raw frames on request, the 10 Hz
 * heartbeat, firmware-update verification, one watchdog kick, cycle statistics. */
#ifndef FOOT_APP_H
#define FOOT_APP_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/ads131m06.h"
#include "foot/comp_filter.h"
#include "foot/config.h"
#include "foot/contact.h"
#include "foot/frames.h"
#include "foot/ft_sensor.h"
#include "foot/fw_update.h"
#include "foot/mpu9250.h"
#include "sf/protocol.h" /* the wire values of these enums */

#define FOOT_WATCHDOG_MS 50u
#define FOOT_FORCE_RATE_HZ 400u
#define FOOT_HEARTBEAT_PERIOD_MS 100u
#define FOOT_CYCLE_WINDOW_TICKS 100u
/* Fault_Can stays up this long after the last refused transmission (hysteresis: a bus that
 * refuses a frame now and then does not toggle the flag at the frame rate). */
#define FOOT_CAN_FAULT_HOLD_MS 100u
/* Nominal time on the wire of a 16-byte TimeSync frame (protocol/README.md bus-load table). */
#define FOOT_TIME_SYNC_WIRE_US 72u

typedef enum {
  FOOT_MODE_IDLE = SF_FOOT_MODE_IDLE,
  FOOT_MODE_STREAM = SF_FOOT_MODE_STREAM,
  FOOT_MODE_STREAM_RAW = SF_FOOT_MODE_STREAM_RAW
} foot_mode;

/* Rolling E2E counters of the frames this node sends. */
typedef enum {
  FOOT_TX_STATE = 0,
  FOOT_TX_RAW_IMU,
  FOOT_TX_RAW_ADC,
  FOOT_TX_HEARTBEAT,
  FOOT_TX_PARAM_REPLY,
  FOOT_TX_FW_STATUS,
  FOOT_TX_KIND_COUNT,
} foot_tx_kind;

typedef struct {
  uint32_t tick_count;
  uint64_t sum;
  uint32_t max;
  uint16_t last_mean, last_max; /* of the last complete window, saturated to 16 bit */
} foot_cycle_stats;

typedef struct {
  foot_config cfg;
  foot_config_status cfg_status;
  foot_config_page cfg_page; /* the page of the A/B pair cfg came from (NONE: defaults) */
  foot_config_save_job save; /* a save in the background; its ParamReply waits for it */
  uint16_t save_param_id;    /* ... and the ParamId of the request it answers */
  uint8_t node;              /* in use since boot (a saved new ID needs a reboot) */

  foot_mpu9250 imu_sole, imu_shank;
  foot_imu_sample sole, shank; /* latest fresh samples */
  uint64_t sole_time_us, shank_time_us;
  foot_cf cf_sole, cf_shank;
  foot_cf_params cf_params;

  foot_ads131m06 adc;
  foot_adc_sample adc_last;
  float adc_sum[ADS131M06_CHANNELS];
  uint8_t adc_count; /* conversions in adc_sum */
  foot_ft ft;
  foot_wrench wrench;
  bool wrench_valid;
  uint8_t wrench_samples; /* conversions averaged into the current wrench */
  foot_contact contact;

  foot_mode mode;
  uint16_t state_rate_hz, raw_rate_hz;
  uint32_t force_phase, state_phase, raw_phase, adc_raw_phase;
  uint32_t heartbeat_ms;

  int64_t host_offset_us; /* host time - local time (mod 2^64), from TimeSync (0 before) */

  foot_frames_rx rx;
  uint8_t tx_counter[FOOT_TX_KIND_COUNT];
  uint32_t rx_rejected;       /* CRC, length, range, counter errors: counted and dropped */
  uint32_t tx_failed;         /* transmissions the controller refused */
  uint32_t tx_failed_seen;    /* tx_failed at the last fault update */
  uint32_t can_fault_hold_ms; /* Fault_Can is up while > 0 (FOOT_CAN_FAULT_HOLD_MS) */
  bool can_init_failed;       /* the controller did not start: a fault until reboot */
  foot_fw_update fw;
  bool reboot_pending;
  uint8_t last_command, last_command_status; /* Heartbeat: the last FootCommand and its outcome */
  uint32_t commands_refused;

  uint64_t tick_count;
  uint32_t led_phase_ms; /* tick_count % 1000, kept apart: no 64-bit divide per tick */
  uint32_t overruns;
  foot_cycle_stats cycles;
  uint32_t reboots; /* resets since power-on (RAM retained across resets) */
} foot_app;

void foot_app_init(foot_app *app);
/* One pass of the super-loop; elapsed_ticks as returned by foot_hal_wait_tick(). */
void foot_app_tick(foot_app *app, uint32_t elapsed_ticks);
/* The parts of the tick (app.c, app_rx.c, app_tx.c) share firmware/src/app_private.h. */

/* Fault_Can: the CAN controller failed to start, or refused a transmission within the last
 * FOOT_CAN_FAULT_HOLD_MS. It clears by itself once the bus takes frames again. */
static inline bool foot_app_can_fault(const foot_app *app) {
  return app->can_init_failed || app->can_fault_hold_ms > 0u;
}

#endif
