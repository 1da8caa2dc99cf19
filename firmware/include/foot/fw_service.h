/* The FwUpdate* frames on a foot, handled the same way by the application and by the
 * bootloader's service on the bus (firmware/boot/README.md "On the bus"): what a
 * FwUpdateControl or FwUpdateData frame does to the transfer (foot/fw_update.h), and the
 * FwUpdateStatus that answers it. A control op is answered at once, or when its work is done
 * (commit: the verification; install: the request written); data chunks are acknowledged
 * once per tick (status_due: the latest NextOffset and error), so a burst of chunks cannot
 * fill the TX FIFO ahead of the foot's other frames. */
#ifndef FOOT_FW_SERVICE_H
#define FOOT_FW_SERVICE_H

#include <stdbool.h>

#include "foot/frames.h"
#include "foot/fw_update.h"

/* Acts on a frame of kind FOOT_RX_FW_CONTROL or FOOT_RX_FW_DATA (others: nothing). True: send
 * the status now; otherwise it goes out when u->status_due says so. */
bool foot_fw_service_handle(foot_fw_update *u, const foot_rx_msg *m);
/* The FwUpdateStatus of the transfer as it stands. */
foot_fw_status_msg foot_fw_service_status(const foot_fw_update *u);
/* Called after a due status was sent (or not: a full TX FIFO) and u->status_due cleared.
 * True: the install request is written and the host told: reboot into the bootloader's
 * swap (on the next tick, once the frame is on the bus). Not sent: status_due again. */
bool foot_fw_service_status_done(foot_fw_update *u, bool sent);

#endif
