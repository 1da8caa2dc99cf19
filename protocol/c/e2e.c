/* End-to-end counter and CRC of the wire protocol; see sf/e2e.h and protocol/README.md. */
#include "sf/e2e.h"

uint16_t sf_crc16_ccitt(uint16_t crc, const uint8_t *data, size_t len)
{
    /* Bitwise: 16 bytes of table-free code; the foot sends ~1.4 kB/s, far below its cost. */
    for (size_t i = 0; i < len; ++i) {
        crc ^= (uint16_t)((uint16_t)data[i] << 8);
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc & 0x8000u) ? (uint16_t)((crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1);
        }
    }
    return crc;
}

uint16_t sf_e2e_crc(uint32_t can_id, const uint8_t *frame, size_t len)
{
    const uint8_t id_bytes[2] = {(uint8_t)(can_id & 0xFFu), (uint8_t)((can_id >> 8) & 0xFFu)};
    uint16_t crc = sf_crc16_ccitt(0xFFFFu, id_bytes, sizeof id_bytes);
    crc = sf_crc16_ccitt(crc, frame, 1u);
    return sf_crc16_ccitt(crc, frame + SF_E2E_HEADER_BYTES, len - SF_E2E_HEADER_BYTES);
}

void sf_e2e_protect(uint32_t can_id, uint8_t *frame, size_t len, uint8_t counter)
{
    frame[0] = counter;
    const uint16_t crc = sf_e2e_crc(can_id, frame, len);
    frame[1] = (uint8_t)(crc & 0xFFu);
    frame[2] = (uint8_t)(crc >> 8);
}

sf_e2e_status_t sf_e2e_check(sf_e2e_rx_t *rx, uint32_t can_id, const uint8_t *frame, size_t len)
{
    if (len < SF_E2E_HEADER_BYTES) {
        return SF_E2E_ERR_SHORT;
    }
    const uint16_t received = (uint16_t)(frame[1] | ((uint16_t)frame[2] << 8));
    if (received != sf_e2e_crc(can_id, frame, len)) {
        return SF_E2E_ERR_CRC;
    }
    const uint8_t counter = frame[0];
    if (!rx->synced) {
        rx->synced = true;
        rx->last_counter = counter;
        return SF_E2E_OK;
    }
    const uint8_t step = (uint8_t)(counter - rx->last_counter); /* modulo 256: wraps */
    rx->last_counter = counter;
    if (step == 0u) {
        return SF_E2E_ERR_REPEATED;
    }
    if (step > SF_E2E_MAX_COUNTER_STEP) {
        return SF_E2E_ERR_COUNTER_JUMP;
    }
    rx->lost_frames += (uint32_t)(step - 1u);
    return SF_E2E_OK;
}
