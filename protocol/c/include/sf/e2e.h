/*
 * End-to-end protection of every frame of the foot and robot buses (protocol/README.md).
 *
 * Layout: byte 0 rolling counter (u8), bytes 1-2 CRC-16/CCITT-FALSE (little-endian).
 * The CRC covers the 11-bit CAN ID (two bytes, little-endian), byte 0 and bytes 3..len-1, so a
 * frame routed under a wrong ID, corrupted, repeated or stale is caught above the CAN CRC.
 * No heap, no globals: the receiver keeps one sf_e2e_rx_t per CAN ID.
 */
#ifndef SF_E2E_H
#define SF_E2E_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SF_E2E_HEADER_BYTES 3u
/* Largest counter step still accepted as "frames were lost" rather than a jump. */
#define SF_E2E_MAX_COUNTER_STEP 4u

/* CRC-16/CCITT-FALSE: poly 0x1021, init 0xFFFF, no reflection, xorout 0 (check 0x29B1). */
uint16_t sf_crc16_ccitt(uint16_t crc, const uint8_t *data, size_t len);

/* The frame's E2E CRC as defined above (len >= 3). */
uint16_t sf_e2e_crc(uint32_t can_id, const uint8_t *frame, size_t len);

/* Writes counter and CRC into bytes 0..2 of a packed frame. */
void sf_e2e_protect(uint32_t can_id, uint8_t *frame, size_t len, uint8_t counter);

/* Another implementation of the same CRC, with sf_crc16_ccitt's contract (continues from
 * crc): the foot MCU passes its CRC calculation unit. The *_with functions below are the
 * ones above with that engine; the layout stays defined here only. */
typedef uint16_t (*sf_crc16_fn_t)(uint16_t crc, const uint8_t *data, size_t len);
uint16_t sf_e2e_crc_with(sf_crc16_fn_t crc16, uint32_t can_id, const uint8_t *frame, size_t len);
void sf_e2e_protect_with(sf_crc16_fn_t crc16, uint32_t can_id, uint8_t *frame, size_t len, uint8_t counter);

typedef enum {
  SF_E2E_OK = 0,
  SF_E2E_ERR_SHORT = 1,       /* shorter than the E2E header */
  SF_E2E_ERR_CRC = 2,         /* CRC mismatch: corrupted or wrong ID */
  SF_E2E_ERR_REPEATED = 3,    /* same counter as the last accepted frame */
  SF_E2E_ERR_COUNTER_JUMP = 4 /* counter moved by more than SF_E2E_MAX_COUNTER_STEP */
} sf_e2e_status_t;

/* Receiver state of one CAN ID. Zero-initialise; the first frame is always accepted. */
typedef struct {
  uint8_t last_counter;
  bool synced;
  uint32_t lost_frames; /* frames missing in accepted counter steps (step - 1 summed) */
} sf_e2e_rx_t;

/* Checks CRC and counter. On a counter jump the state re-synchronises to the new counter, so
 * the next in-order frame is accepted again; on CRC error the state is left unchanged. */
sf_e2e_status_t sf_e2e_check(sf_e2e_rx_t *rx, uint32_t can_id, const uint8_t *frame, size_t len);
sf_e2e_status_t sf_e2e_check_with(sf_crc16_fn_t crc16, sf_e2e_rx_t *rx, uint32_t can_id, const uint8_t *frame,
                                  size_t len);

#ifdef __cplusplus
}
#endif

#endif /* SF_E2E_H */
