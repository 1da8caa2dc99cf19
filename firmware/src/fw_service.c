#include "foot/fw_service.h"

#include "sf/protocol.h" /* the update op codes (SF_FW_OP_*) */

static bool control(foot_fw_update *u, const struct foot_rx_fw_control *c) {
  switch (c->op) {
    case SF_FW_OP_BEGIN: foot_fw_begin(u, c->image_size, c->image_crc32, c->allow_downgrade); return true;
    case SF_FW_OP_COMMIT: foot_fw_commit(u); return !u->verifying; /* the status goes out when verification ends */
    case SF_FW_OP_INSTALL:
      foot_fw_install(u);
      return u->state != SF_FW_STATE_INSTALLING; /* answered when the request is written */
    case SF_FW_OP_CONFIRM:
      u->error = foot_fw_confirm(u) == FOOT_HAL_OK ? SF_FW_ERROR_NONE : SF_FW_ERROR_FLASH;
      return true;
    default: foot_fw_abort(u); return true;
  }
}

bool foot_fw_service_handle(foot_fw_update *u, const foot_rx_msg *m) {
  switch (m->kind) {
    case FOOT_RX_FW_CONTROL: return control(u, &m->u.fw_control);
    case FOOT_RX_FW_DATA:
      foot_fw_data(u, m->u.fw_data.offset, m->u.fw_data.data, m->u.fw_data.length);
      u->status_due = true; /* one acknowledgement per tick for all of its chunks */
      return false;
    default: return false;
  }
}

foot_fw_status_msg foot_fw_service_status(const foot_fw_update *u) {
  foot_fw_status_msg m = {(uint8_t)u->state, u->next_offset, (uint8_t)u->error};
  return m;
}

bool foot_fw_service_status_done(foot_fw_update *u, bool sent) {
  if (!u->reboot_due) return false;
  u->status_due = !sent; /* a full TX FIFO: the status goes again next tick */
  return sent;
}
