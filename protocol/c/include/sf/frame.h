/*
 * Frame-level encode/decode of any message of protocol/foot_bus.dbc by its CAN ID: the
 * generated codecs (cantools) plus the E2E check and a range check on the physical values.
 * Each way a frame can be bad has its own status; no decoder reads past `len`.
 */
#ifndef SF_FRAME_H
#define SF_FRAME_H

#include <stddef.h>
#include <stdint.h>

#include "sf_protocol_msgtable.h"
#include "sf/e2e.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  SF_FRAME_OK = 0,
  SF_FRAME_ERR_UNKNOWN_ID = 1,   /* ID not in the DBC */
  SF_FRAME_ERR_LENGTH = 2,       /* length differs from the DBC's */
  SF_FRAME_ERR_CRC = 3,          /* E2E CRC mismatch */
  SF_FRAME_ERR_REPEATED = 4,     /* counter equal to the previous frame's */
  SF_FRAME_ERR_COUNTER_JUMP = 5, /* counter skipped more than SF_E2E_MAX_COUNTER_STEP */
  SF_FRAME_ERR_RANGE = 6         /* a physical value outside its DBC range */
} sf_frame_status_t;

/* Receiver state: one E2E counter state per message of the DBC. Zero-initialise. */
typedef struct {
  sf_e2e_rx_t per_msg[SF_MSG_COUNT];
} sf_frame_rx_t;

/* Stable lower-case name of a status ("ok", "unknown_id", ...), as used by the vectors. */
const char *sf_frame_status_name(sf_frame_status_t status);

/* Decodes one frame. `rx` may be NULL to skip the counter check (CRC is always checked).
 * On success *info (if not NULL) is the message and values[] (SF_MSG_MAX_SIGNALS long)
 * holds every signal's physical value in DBC order. `out_index` (if not NULL) receives the
 * index of the first signal out of range. */
sf_frame_status_t sf_frame_decode(sf_frame_rx_t *rx, uint32_t can_id, const uint8_t *data, size_t len,
                                  const sf_msg_info_t **info, double *values, size_t *out_index);

/* Encodes physical values (DBC order; the E2E signals' values are ignored) into `data`,
 * protects it with `counter` and the CRC, and returns the frame length; returns -1 for an
 * unknown ID or a buffer smaller than the message. A value beyond its signal's raw limits is
 * sent as the nearest limit (never wrapped), NaN as 0; any double input is defined. */
int sf_frame_encode(uint32_t can_id, const double *values, uint8_t counter, uint8_t *data, size_t size);

#ifdef __cplusplus
}
#endif

#endif /* SF_FRAME_H */
