/* CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0; check 0x29B1),
 * table-driven: the ADS131M06 frame CRC. Same function as the protocol's sf_crc16_ccitt,
 * which is bitwise (small, used at frame rate); this one runs on every ADC frame. */
#ifndef FOOT_CRC16_H
#define FOOT_CRC16_H

#include <stddef.h>
#include <stdint.h>

uint16_t foot_crc16_ccitt(uint16_t crc, const uint8_t *data, size_t len);

#endif
