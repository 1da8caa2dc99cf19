/* Generic frame decode/encode over the generated message table; see sf/frame.h. */
#include "sf/frame.h"

#include <math.h>

/* The two E2E signals lead every message (protocol/README.md) and are not range-checked. */
#define E2E_SIGNALS 2u

const char *sf_frame_status_name(sf_frame_status_t status) {
  switch (status) {
    case SF_FRAME_OK: return "ok";
    case SF_FRAME_ERR_UNKNOWN_ID: return "unknown_id";
    case SF_FRAME_ERR_LENGTH: return "length";
    case SF_FRAME_ERR_CRC: return "crc";
    case SF_FRAME_ERR_REPEATED: return "repeated";
    case SF_FRAME_ERR_COUNTER_JUMP: return "counter_jump";
    case SF_FRAME_ERR_RANGE: return "range";
  }
  return "invalid_status";
}

static int in_range(const sf_signal_info_t *s, double value) {
  if (s->is_float) {
    return isfinite(value) && value >= s->minimum && value <= s->maximum;
  }
  const double half_step = 0.5 * fabs(s->scale);
  return value >= s->minimum - half_step && value <= s->maximum + half_step;
}

sf_frame_status_t sf_frame_decode(sf_frame_rx_t *rx, uint32_t can_id, const uint8_t *data, size_t len,
                                  const sf_msg_info_t **info, double *values, size_t *out_index) {
  const sf_msg_info_t *msg = sf_msg_find(can_id);
  if (msg == NULL) {
    return SF_FRAME_ERR_UNKNOWN_ID;
  }
  if (info != NULL) {
    *info = msg;
  }
  if (len != msg->length) {
    return SF_FRAME_ERR_LENGTH;
  }
  sf_e2e_rx_t scratch = {0u, false, 0u};
  sf_e2e_rx_t *state = rx != NULL ? &rx->per_msg[msg - sf_msg_table] : &scratch;
  switch (sf_e2e_check(state, can_id, data, len)) {
    case SF_E2E_OK: break;
    case SF_E2E_ERR_SHORT: return SF_FRAME_ERR_LENGTH;
    case SF_E2E_ERR_CRC: return SF_FRAME_ERR_CRC;
    case SF_E2E_ERR_REPEATED: return SF_FRAME_ERR_REPEATED;
    case SF_E2E_ERR_COUNTER_JUMP: return SF_FRAME_ERR_COUNTER_JUMP;
  }
  if (msg->decode(data, len, values) != 0) {
    return SF_FRAME_ERR_LENGTH;
  }
  for (size_t i = E2E_SIGNALS; i < msg->signal_count; ++i) {
    if (!in_range(&msg->signals[i], values[i])) {
      if (out_index != NULL) {
        *out_index = i;
      }
      return SF_FRAME_ERR_RANGE;
    }
  }
  return SF_FRAME_OK;
}

int sf_frame_encode(uint32_t can_id, const double *values, uint8_t counter, uint8_t *data, size_t size) {
  const sf_msg_info_t *msg = sf_msg_find(can_id);
  if (msg == NULL || size < msg->length) {
    return -1;
  }
  const int len = msg->encode(values, data, size);
  if (len != (int)msg->length) {
    return -1;
  }
  sf_e2e_protect(can_id, data, (size_t)len, counter);
  return len;
}
