/* Foot -> host frames: the typed codec of each message type (one layout whatever the node,
 * generated from protocol/sf_protocol.yaml), the ID SF_<TYPE>_ID(node), then E2E protection.
 * Scales and ranges are the description's (sf/protocol.h). */
#include "foot/frames.h"

#include <math.h>
#include <string.h>

#include "sf/protocol.h"
#include "sf_protocol_codec.h"

/* Round to the nearest raw step and saturate at +-range (never wrap). Rounding by adding
 * +-0.5 and truncating (vcvt) instead of roundf(): the M4F has no rounding instruction and
 * roundf is a library call, 14 of them per FootState. per_step = 1 / the signal's scale (an
 * exact float for every scale used): a multiply, not a 14-cycle divide. */
static int16_t raw16(float value, float per_step, float range) {
  if (isnan(value)) return 0;
  if (value > range) value = range;
  if (value < -range) value = -range;
  float r = value * per_step;
  r += r >= 0.0f ? 0.5f : -0.5f;
  if (r > 32767.0f) r = 32767.0f;
  if (r < -32768.0f) r = -32768.0f;
  return (int16_t)r;
}

/* A signal's per-step and range as floats (compile-time constants). */
#define STEP(sig) ((float)SF_##sig##_PER_STEP)
#define RANGE(sig) ((float)SF_##sig##_MAX)
#define RAW16(value, sig) raw16((value), STEP(sig), RANGE(sig))

static bool foot_node(uint8_t node) { return node >= SF_FIRST_FOOT_NODE && node < SF_FIRST_FOOT_NODE + SF_NUM_FEET; }

static bool finish(uint32_t id, int len, uint8_t counter, foot_can_frame *out) {
  if (len < 0) return false;
  out->id = id;
  out->len = (uint8_t)len;
  sf_e2e_protect_with(foot_hal_crc16_ccitt, id, out->data, (size_t)len, counter);
  return true;
}

/* Packs message type `msg` (sf_<msg>_t filled by FILL) for `node`. */
#define PACK(msg, MSG, FILL)                                          \
  do {                                                                \
    if (!foot_node(node)) return false;                               \
    struct sf_##msg##_t m;                                            \
    sf_##msg##_init(&m);                                              \
    FILL(m, v);                                                       \
    const int len = sf_##msg##_pack(out->data, &m, sizeof out->data); \
    return finish(SF_##MSG##_ID(node), len, counter, out);            \
  } while (0)

#define FILL_STATE(m, v)                                                                                     \
  do {                                                                                                       \
    (m).sample_time_us = (v)->sample_time_us;                                                                \
    (m).sole_quat_w = RAW16((v)->sole_q[0], FOOT_STATE_SOLE_QUAT_W);                                         \
    (m).sole_quat_x = RAW16((v)->sole_q[1], FOOT_STATE_SOLE_QUAT_X);                                         \
    (m).sole_quat_y = RAW16((v)->sole_q[2], FOOT_STATE_SOLE_QUAT_Y);                                         \
    (m).sole_quat_z = RAW16((v)->sole_q[3], FOOT_STATE_SOLE_QUAT_Z);                                         \
    (m).shank_quat_w = RAW16((v)->shank_q[0], FOOT_STATE_SHANK_QUAT_W);                                      \
    (m).shank_quat_x = RAW16((v)->shank_q[1], FOOT_STATE_SHANK_QUAT_X);                                      \
    (m).shank_quat_y = RAW16((v)->shank_q[2], FOOT_STATE_SHANK_QUAT_Y);                                      \
    (m).shank_quat_z = RAW16((v)->shank_q[3], FOOT_STATE_SHANK_QUAT_Z);                                      \
    (m).force_x = RAW16((v)->force_n[0], FOOT_STATE_FORCE_X);                                                \
    (m).force_y = RAW16((v)->force_n[1], FOOT_STATE_FORCE_Y);                                                \
    (m).force_z = RAW16((v)->force_n[2], FOOT_STATE_FORCE_Z);                                                \
    (m).torque_x = RAW16((v)->torque_nm[0], FOOT_STATE_TORQUE_X);                                            \
    (m).torque_y = RAW16((v)->torque_nm[1], FOOT_STATE_TORQUE_Y);                                            \
    (m).torque_z = RAW16((v)->torque_nm[2], FOOT_STATE_TORQUE_Z);                                            \
    (m).contact = (v)->contact;                                                                              \
    (m).contact_hint = (v)->contact_hint;                                                                    \
    (m).orientation_valid = (v)->orientation_valid;                                                          \
    (m).shank_valid = (v)->shank_valid;                                                                      \
    (m).wrench_valid = (v)->wrench_valid;                                                                    \
    (m).accel_accepted = (v)->accel_accepted;                                                                \
    (m).saturated_fxy = (v)->saturated_fxy;                                                                  \
    (m).saturated_fz = (v)->saturated_fz;                                                                    \
    (m).saturated_torque = (v)->saturated_torque;                                                            \
    (m).fault_imu_sole = (v)->fault_imu_sole;                                                                \
    (m).fault_imu_shank = (v)->fault_imu_shank;                                                              \
    (m).fault_adc = (v)->fault_adc;                                                                          \
    (m).fault_config = (v)->fault_config;                                                                    \
    (m).fault_can = (v)->fault_can;                                                                          \
    (m).adc_samples =                                                                                        \
        (v)->adc_samples > SF_FOOT_STATE_ADC_SAMPLES_MAX ? SF_FOOT_STATE_ADC_SAMPLES_MAX : (v)->adc_samples; \
  } while (0)

bool foot_frames_pack_state(uint8_t node, uint8_t counter, const foot_state_msg *v, foot_can_frame *out) {
  PACK(foot_state, FOOT_STATE, FILL_STATE);
}

#define FILL_RAW_IMU(m, v)                                         \
  do {                                                             \
    (m).sample_time_us = (v)->sample_time_us;                      \
    (m).sole_accel_x = (v)->sole_accel[0];                         \
    (m).sole_accel_y = (v)->sole_accel[1];                         \
    (m).sole_accel_z = (v)->sole_accel[2];                         \
    (m).shank_accel_x = (v)->shank_accel[0];                       \
    (m).shank_accel_y = (v)->shank_accel[1];                       \
    (m).shank_accel_z = (v)->shank_accel[2];                       \
    (m).sole_gyro_x = (v)->sole_gyro[0];                           \
    (m).sole_gyro_y = (v)->sole_gyro[1];                           \
    (m).sole_gyro_z = (v)->sole_gyro[2];                           \
    (m).shank_gyro_x = (v)->shank_gyro[0];                         \
    (m).shank_gyro_y = (v)->shank_gyro[1];                         \
    (m).shank_gyro_z = (v)->shank_gyro[2];                         \
    (m).sole_temp = RAW16((v)->sole_temp_c, RAW_IMU_SOLE_TEMP);    \
    (m).shank_temp = RAW16((v)->shank_temp_c, RAW_IMU_SHANK_TEMP); \
  } while (0)

bool foot_frames_pack_raw_imu(uint8_t node, uint8_t counter, const foot_raw_imu_msg *v, foot_can_frame *out) {
  PACK(raw_imu, RAW_IMU, FILL_RAW_IMU);
}

#define FILL_RAW_ADC(m, v)                    \
  do {                                        \
    (m).sample_time_us = (v)->sample_time_us; \
    (m).bridge0 = (v)->bridge[0];             \
    (m).bridge1 = (v)->bridge[1];             \
    (m).bridge2 = (v)->bridge[2];             \
    (m).bridge3 = (v)->bridge[3];             \
    (m).bridge4 = (v)->bridge[4];             \
    (m).bridge5 = (v)->bridge[5];             \
    (m).adc_status = (v)->status;             \
  } while (0)

bool foot_frames_pack_raw_adc(uint8_t node, uint8_t counter, const foot_raw_adc_msg *v, foot_can_frame *out) {
  PACK(raw_adc, RAW_ADC, FILL_RAW_ADC);
}

#define FILL_HEARTBEAT(m, v)                            \
  do {                                                  \
    (m).fw_version_major = (v)->fw_major;               \
    (m).fw_version_minor = (v)->fw_minor;               \
    (m).fw_version_patch = (v)->fw_patch;               \
    (m).node_id = (v)->node_id;                         \
    (m).mode = (v)->mode;                               \
    (m).uptime_ms = (v)->uptime_ms;                     \
    (m).tick_cycles_mean = (v)->tick_cycles_mean;       \
    (m).tick_cycles_max = (v)->tick_cycles_max;         \
    (m).imu_sole_faults = (v)->imu_sole_faults;         \
    (m).imu_shank_faults = (v)->imu_shank_faults;       \
    (m).adc_crc_errors = (v)->adc_crc_errors;           \
    (m).adc_status_errors = (v)->adc_status_errors;     \
    (m).can_rx_lost = (v)->can_rx_lost;                 \
    (m).can_tx_dropped = (v)->can_tx_dropped;           \
    (m).reinits = (v)->reinits;                         \
    (m).reboots = (v)->reboots;                         \
    (m).config_valid = (v)->config_valid;               \
    (m).imu_sole_ok = (v)->imu_sole_ok;                 \
    (m).imu_shank_ok = (v)->imu_shank_ok;               \
    (m).adc_ok = (v)->adc_ok;                           \
    (m).state_rate_hz = (v)->state_rate_hz;             \
    (m).last_command = (v)->last_command;               \
    (m).last_command_status = (v)->last_command_status; \
    (m).commands_refused = (v)->commands_refused;       \
    (m).config_page_b = (v)->config_page_b;             \
    (m).build_id = (v)->build_id;                       \
    (m).image_phase = (v)->image_phase;                 \
  } while (0)

bool foot_frames_pack_heartbeat(uint8_t node, uint8_t counter, const foot_heartbeat_msg *v, foot_can_frame *out) {
  PACK(heartbeat, HEARTBEAT, FILL_HEARTBEAT);
}

#define FILL_PARAM_REPLY(m, v)    \
  do {                            \
    (m).op = (v)->op;             \
    (m).param_id = (v)->param_id; \
    (m).value = (v)->value;       \
    (m).status = (v)->status;     \
  } while (0)

bool foot_frames_pack_param_reply(uint8_t node, uint8_t counter, const foot_param_reply_msg *v, foot_can_frame *out) {
  PACK(param_reply, PARAM_REPLY, FILL_PARAM_REPLY);
}

#define FILL_FW_STATUS(m, v)            \
  do {                                  \
    (m).state = (v)->state;             \
    (m).next_offset = (v)->next_offset; \
    (m).error = (v)->error;             \
  } while (0)

bool foot_frames_pack_fw_status(uint8_t node, uint8_t counter, const foot_fw_status_msg *v, foot_can_frame *out) {
  PACK(fw_update_status, FW_UPDATE_STATUS, FILL_FW_STATUS);
}
