/* Host -> foot frames: ID and length check, E2E check, unpack with the message type's
 * generated codec (one layout whatever the node), range check of every enum and length
 * against the protocol description's limits (sf/protocol.h). */
#include <math.h>
#include <string.h>

#include "foot/frames.h"
#include "sf/protocol.h"
#include "sf_protocol_codec.h"

/* The kind and length of a frame this node consumes: the broadcasts, and the per-foot
 * host -> foot types addressed to `node`. */
static bool classify(uint8_t node, uint32_t id, foot_rx_kind *kind, uint8_t *len) {
  if (id == SF_TIME_SYNC_ID) {
    *kind = FOOT_RX_TIME_SYNC;
    *len = SF_TIME_SYNC_BYTES;
    return true;
  }
  if (id == SF_CONTACT_HINT_ID) {
    *kind = FOOT_RX_CONTACT_HINT;
    *len = SF_CONTACT_HINT_BYTES;
    return true;
  }
  if (id == SF_FOOT_COMMAND_ALL_ID) {
    *kind = FOOT_RX_COMMAND_ALL;
    *len = SF_FOOT_COMMAND_BYTES;
    return true;
  }
  if (SF_ID_NODE(id) != node) return false;
  switch (SF_ID_TYPE(id)) {
    case SF_TYPE_FOOT_COMMAND:
      *kind = FOOT_RX_COMMAND;
      *len = SF_FOOT_COMMAND_BYTES;
      return true;
    case SF_TYPE_PARAM_REQUEST:
      *kind = FOOT_RX_PARAM_REQUEST;
      *len = SF_PARAM_REQUEST_BYTES;
      return true;
    case SF_TYPE_FW_UPDATE_CONTROL:
      *kind = FOOT_RX_FW_CONTROL;
      *len = SF_FW_UPDATE_CONTROL_BYTES;
      return true;
    case SF_TYPE_FW_UPDATE_DATA:
      *kind = FOOT_RX_FW_DATA;
      *len = SF_FW_UPDATE_DATA_BYTES;
      return true;
    default: return false;
  }
}

static void put_u64_le(uint8_t *dst, uint64_t v) {
  for (int i = 0; i < 8; ++i) dst[i] = (uint8_t)(v >> (8 * i));
}

static bool unpack(uint8_t node, foot_rx_kind kind, const foot_can_frame *f, foot_rx_msg *o) {
  switch (kind) {
    case FOOT_RX_TIME_SYNC: {
      struct sf_time_sync_t m;
      if (sf_time_sync_unpack(&m, f->data, f->len) != 0) return false;
      o->u.host_time_us = m.host_time_us;
      return true;
    }
    case FOOT_RX_CONTACT_HINT: {
      struct sf_contact_hint_t m;
      if (sf_contact_hint_unpack(&m, f->data, f->len) != 0) return false;
      const uint8_t hints[SF_NUM_FEET] = {m.hint_lf, m.hint_rf, m.hint_lh, m.hint_rh};
      o->u.hint = hints[node - SF_FIRST_FOOT_NODE];
      return true;
    }
    case FOOT_RX_COMMAND:
    case FOOT_RX_COMMAND_ALL: { /* FootCommand_<foot> and FootCommand_ALL: one layout */
      struct sf_foot_command_t m;
      if (sf_foot_command_unpack(&m, f->data, f->len) != 0) return false;
      o->u.command.command = m.command;
      o->u.command.mode = m.mode;
      o->u.command.state_rate_hz = m.state_rate_hz;
      o->u.command.raw_rate_hz = m.raw_rate_hz;
      return true;
    }
    case FOOT_RX_PARAM_REQUEST: {
      struct sf_param_request_t m;
      if (sf_param_request_unpack(&m, f->data, f->len) != 0) return false;
      o->u.param.op = m.op;
      o->u.param.param_id = m.param_id;
      o->u.param.value = m.value;
      return true;
    }
    case FOOT_RX_FW_CONTROL: {
      struct sf_fw_update_control_t m;
      if (sf_fw_update_control_unpack(&m, f->data, f->len) != 0) return false;
      o->u.fw_control.op = m.op;
      o->u.fw_control.image_size = m.image_size;
      o->u.fw_control.image_crc32 = m.image_crc32;
      o->u.fw_control.allow_downgrade = m.allow_downgrade != 0u;
      return true;
    }
    case FOOT_RX_FW_DATA: {
      struct sf_fw_update_data_t m;
      if (sf_fw_update_data_unpack(&m, f->data, f->len) != 0) return false;
      o->u.fw_data.offset = m.offset;
      o->u.fw_data.length = m.length;
      const uint64_t words[6] = {m.data0, m.data1, m.data2, m.data3, m.data4, m.data5};
      for (int i = 0; i < 6; ++i) put_u64_le(o->u.fw_data.data + 8 * i, words[i]);
      return true;
    }
    default: return false;
  }
}

/* ParamRequest.Value's limit (the description's): an infinite or larger value was accepted
 * (only NaN was refused) and echoed in a ParamReply the host then rejected (seen while writing
 * the RX fuzz target). */
#define PARAM_VALUE_MAX ((float)SF_PARAM_REQUEST_VALUE_MAX)

static bool in_range(const foot_rx_msg *o) {
  switch (o->kind) {
    case FOOT_RX_CONTACT_HINT: return o->u.hint <= SF_HINT_MAX;
    case FOOT_RX_COMMAND:
    case FOOT_RX_COMMAND_ALL:
      return o->u.command.command <= SF_COMMAND_MAX && o->u.command.mode <= SF_FOOT_MODE_MAX &&
             o->u.command.state_rate_hz <= SF_FOOT_COMMAND_STATE_RATE_HZ_MAX &&
             o->u.command.raw_rate_hz <= SF_FOOT_COMMAND_RAW_RATE_HZ_MAX;
    case FOOT_RX_PARAM_REQUEST: /* the DBC range of Value: finite, |v| <= 3.4e38 */
      return o->u.param.op <= SF_PARAM_OP_MAX && isfinite(o->u.param.value) &&
             fabsf(o->u.param.value) <= PARAM_VALUE_MAX;
    case FOOT_RX_FW_CONTROL: return o->u.fw_control.op <= SF_FW_OP_MAX;
    case FOOT_RX_FW_DATA: return o->u.fw_data.length <= SF_FW_UPDATE_DATA_LENGTH_MAX;
    default: return true;
  }
}

foot_rx_status foot_frames_decode(foot_frames_rx *rx, uint8_t node, const foot_can_frame *frame, foot_rx_msg *out) {
  foot_rx_kind kind;
  uint8_t len;
  const bool foot = node >= SF_FIRST_FOOT_NODE && node < SF_FIRST_FOOT_NODE + SF_NUM_FEET;
  if (!foot || !classify(node, frame->id, &kind, &len)) return FOOT_RX_NOT_MINE;
  if (frame->len != len) return FOOT_RX_BAD_LENGTH;
  switch (sf_e2e_check_with(foot_hal_crc16_ccitt, &rx->e2e[kind], frame->id, frame->data, frame->len)) {
    case SF_E2E_OK: break;
    case SF_E2E_ERR_REPEATED: return FOOT_RX_REPEATED;
    case SF_E2E_ERR_COUNTER_JUMP: return FOOT_RX_COUNTER_JUMP;
    default: return FOOT_RX_BAD_CRC;
  }
  memset(out, 0, sizeof *out);
  out->kind = kind;
  if (!unpack(node, kind, frame, out)) return FOOT_RX_BAD_LENGTH;
  return in_range(out) ? FOOT_RX_OK : FOOT_RX_BAD_RANGE;
}
