/* Foot-bus frames (protocol/sf_protocol.yaml) packed and unpacked with the generated codec of
 * each message type and protected with the protocol's E2E counter + CRC. One ELF serves all
 * four feet: every function takes the node ID from the config page, which selects the CAN ID
 * (type << 4) | node; the layout is the type's, whatever the node. */
#ifndef FOOT_FRAMES_H
#define FOOT_FRAMES_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/hal.h"
#include "sf/e2e.h"

/* FootState in physical units; packing rounds to the DBC step and saturates at its range. */
typedef struct {
  uint32_t sample_time_us;
  float sole_q[4]; /* w, x, y, z */
  float shank_q[4];
  float force_n[3];
  float torque_nm[3];
  uint8_t contact;      /* 0 swing, 1 stance, 2 unknown */
  uint8_t contact_hint; /* 0 none, 1 swing, 2 stance */
  bool orientation_valid, shank_valid, wrench_valid, accel_accepted;
  bool saturated_fxy, saturated_fz, saturated_torque;
  bool fault_imu_sole, fault_imu_shank, fault_adc, fault_config, fault_can;
  uint8_t adc_samples;
} foot_state_msg;

/* Raw sensor words as read (MPU-9250 LSBs; the DBC scales are exactly one LSB). */
typedef struct {
  uint32_t sample_time_us;
  int16_t sole_accel[3], shank_accel[3], sole_gyro[3], shank_gyro[3];
  float sole_temp_c, shank_temp_c;
} foot_raw_imu_msg;

typedef struct {
  uint32_t sample_time_us;
  int32_t bridge[6];
  uint16_t status;
} foot_raw_adc_msg;

typedef struct {
  uint8_t fw_major, fw_minor, fw_patch, node_id, mode;
  uint32_t uptime_ms;
  uint16_t tick_cycles_mean, tick_cycles_max;
  uint16_t imu_sole_faults, imu_shank_faults, adc_crc_errors, adc_status_errors;
  uint16_t can_rx_lost, can_tx_dropped, reinits;
  uint8_t reboots;
  bool config_valid, imu_sole_ok, imu_shank_ok, adc_ok;
  uint16_t state_rate_hz;
  uint8_t last_command, last_command_status, commands_refused;
  bool config_page_b;
  uint32_t build_id;   /* of the running image (its descriptor) */
  uint8_t image_phase; /* foot_boot_phase of the running image */
} foot_heartbeat_msg;

typedef struct {
  uint8_t op;
  uint16_t param_id;
  float value;
  uint8_t status;
} foot_param_reply_msg;

typedef struct {
  uint8_t state;
  uint32_t next_offset;
  uint8_t error;
} foot_fw_status_msg;

/* Each returns false only for a node ID outside 1..4. */
bool foot_frames_pack_state(uint8_t node, uint8_t counter, const foot_state_msg *m, foot_can_frame *out);
bool foot_frames_pack_raw_imu(uint8_t node, uint8_t counter, const foot_raw_imu_msg *m, foot_can_frame *out);
bool foot_frames_pack_raw_adc(uint8_t node, uint8_t counter, const foot_raw_adc_msg *m, foot_can_frame *out);
bool foot_frames_pack_heartbeat(uint8_t node, uint8_t counter, const foot_heartbeat_msg *m, foot_can_frame *out);
bool foot_frames_pack_param_reply(uint8_t node, uint8_t counter, const foot_param_reply_msg *m, foot_can_frame *out);
bool foot_frames_pack_fw_status(uint8_t node, uint8_t counter, const foot_fw_status_msg *m, foot_can_frame *out);

/* ---- host -> foot ---- */
typedef enum {
  FOOT_RX_TIME_SYNC = 0,
  FOOT_RX_CONTACT_HINT,
  FOOT_RX_COMMAND,     /* to this node */
  FOOT_RX_COMMAND_ALL, /* to every foot */
  FOOT_RX_PARAM_REQUEST,
  FOOT_RX_FW_CONTROL,
  FOOT_RX_FW_DATA,
  FOOT_RX_KIND_COUNT,
} foot_rx_kind;

typedef struct {
  foot_rx_kind kind;
  union {
    uint64_t host_time_us;
    uint8_t hint; /* this node's entry of ContactHint */
    struct {
      uint8_t command, mode;
      uint16_t state_rate_hz, raw_rate_hz;
    } command;
    struct {
      uint8_t op;
      uint16_t param_id;
      float value;
    } param;
    struct foot_rx_fw_control {
      uint8_t op;
      uint32_t image_size, image_crc32;
      bool allow_downgrade;
    } fw_control;
    struct {
      uint32_t offset;
      uint8_t length;
      uint8_t data[48];
    } fw_data;
  } u;
} foot_rx_msg;

typedef enum {
  FOOT_RX_OK = 0,
  FOOT_RX_NOT_MINE, /* an ID this node does not consume */
  FOOT_RX_BAD_LENGTH,
  FOOT_RX_BAD_CRC,
  FOOT_RX_REPEATED,
  FOOT_RX_COUNTER_JUMP,
  FOOT_RX_BAD_RANGE, /* enum or length beyond the DBC range, NaN value */
} foot_rx_status;

/* Receiver state: one E2E counter per received message. Zero-initialise. */
typedef struct {
  sf_e2e_rx_t e2e[FOOT_RX_KIND_COUNT];
} foot_frames_rx;

foot_rx_status foot_frames_decode(foot_frames_rx *rx, uint8_t node, const foot_can_frame *frame, foot_rx_msg *out);

#endif
