/* stm32g4 port: FDCAN1, CAN FD with bit-rate switching (BOARD.md bit timing), TX FIFO of
 * three buffers, RX FIFO0 fed by two classic standard-ID filters (own node, broadcast). */
#include <string.h>

#include "foot/hal.h"
#include "regs.h"
#include "sf/protocol.h"

#define INIT_POLLS 100000u

static foot_can_counters counters;

static const uint8_t dlc_to_len[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};

static uint32_t len_to_dlc(uint8_t len) {
  for (uint32_t dlc = 0; dlc < 16u; ++dlc) {
    if (dlc_to_len[dlc] >= len) return dlc;
  }
  return 15u;
}

static bool set_init(bool on) {
  if (on)
    FDCAN_CCCR |= FDCAN_CCCR_INIT;
  else
    FDCAN_CCCR &= ~FDCAN_CCCR_INIT;
  for (uint32_t i = 0; i < INIT_POLLS; ++i) {
    if (((FDCAN_CCCR & FDCAN_CCCR_INIT) != 0u) == on) return true;
  }
  return false;
}

static uint32_t std_filter(uint32_t id, uint32_t mask) {
  /* SFT = 10 (classic id/mask), SFEC = 001 (store in RX FIFO0). */
  return (2u << 30) | (1u << 27) | ((id & 0x7FFu) << 16) | (mask & 0x7FFu);
}

foot_hal_status foot_hal_can_init(uint8_t node_id) {
  memset(&counters, 0, sizeof counters);
  if (!set_init(true)) return FOOT_HAL_TIMEOUT;
  FDCAN_CCCR |= FDCAN_CCCR_CCE;
  FDCAN_CCCR |= FDCAN_CCCR_FDOE | FDCAN_CCCR_BRSE;
  /* Nominal 1 Mbit/s: 170 tq = 1 sync + 135 + 34, SJW 34. Fields hold value - 1. */
  FDCAN_NBTP = (33u << 25) | (0u << 16) | (134u << 8) | 33u;
  /* Data 5 Mbit/s: 34 tq = 1 sync + 27 + 6, SJW 6, transceiver delay compensation on. */
  FDCAN_DBTP = FDCAN_DBTP_TDC | (0u << 16) | (26u << 8) | (5u << 4) | 5u;
  /* Secondary sample point at the data sample point: 1 + 27 tq after the edge. */
  FDCAN_TDCR = (28u << 8) | 0u;
  /* Message RAM is not cleared by reset; stale elements would match as filters. */
  for (uint32_t off = 0; off < FDCAN_RAM_BYTES; off += 4u) REG32(FDCAN1_RAM + off) = 0u;
  REG32(FDCAN_RAM_STD_FILTER + 0u) = std_filter(node_id, SF_NODE_MASK);
  REG32(FDCAN_RAM_STD_FILTER + 4u) = std_filter(SF_NODE_ALL, SF_NODE_MASK);
  FDCAN_RXGFC = (2u << FDCAN_RXGFC_LSS_SHIFT) | FDCAN_RXGFC_ANFS_REJECT | FDCAN_RXGFC_ANFE_REJECT | FDCAN_RXGFC_RRFS |
                FDCAN_RXGFC_RRFE;
  FDCAN_TXBC = 0u; /* TFQM = 0: FIFO, frames leave in the order they were queued */
  FDCAN_IR = 0xFFFFFFFFu;
  return set_init(false) ? FOOT_HAL_OK : FOOT_HAL_TIMEOUT;
}

static void recover_bus_off(void) {
  /* After bus-off the controller sits in INIT; leaving INIT starts the 128 x 11 recessive
   * bits recovery sequence required by ISO 11898-1. */
  if ((FDCAN_PSR & FDCAN_PSR_BO) != 0u && (FDCAN_CCCR & FDCAN_CCCR_INIT) != 0u) {
    counters.bus_off++;
    FDCAN_CCCR &= ~FDCAN_CCCR_INIT;
  }
}

foot_hal_status foot_hal_can_send(const foot_can_frame *frame) {
  if (frame->len > FOOT_CAN_MAX_LEN || frame->id > 0x7FFu) return FOOT_HAL_BAD_ARG;
  recover_bus_off();
  uint32_t fqs = FDCAN_TXFQS;
  if ((fqs & FDCAN_TXFQS_TFQF) != 0u) {
    counters.tx_dropped++;
    return FOOT_HAL_BUSY;
  }
  uint32_t idx = (fqs & FDCAN_TXFQS_TFQPI_MASK) >> FDCAN_TXFQS_TFQPI_SHIFT;
  uint32_t el = FDCAN_RAM_TXBUF + idx * FDCAN_RAM_ELEMENT_BYTES;
  uint32_t dlc = len_to_dlc(frame->len);
  REG32(el) = (frame->id & 0x7FFu) << 18;
  REG32(el + 4u) = (dlc << 16) | (1u << 21) | (1u << 20); /* FDF, BRS */
  uint32_t padded = dlc_to_len[dlc];
  const uint8_t *d = frame->data;
  uint32_t i = 0;
  for (; i + 4u <= frame->len; i += 4u) { /* whole words: the common case (DBC lengths) */
    uint32_t w;
    memcpy(&w, d + i, 4u); /* one (unaligned) LDR: little-endian, as the message RAM wants */
    REG32(el + 8u + i) = w;
  }
  for (; i < padded; i += 4u) {
    uint32_t w = 0;
    for (uint32_t b = 0; b < 4u; ++b) {
      /* Lengths between the FD steps are padded with 0xCC (the ISO-TP convention). */
      uint32_t k = i + b;
      w |= (k < frame->len ? (uint32_t)d[k] : 0xCCu) << (8u * b);
    }
    REG32(el + 8u + i) = w;
  }
  FDCAN_TXBAR = 1u << idx;
  return FOOT_HAL_OK;
}

bool foot_hal_can_receive(foot_can_frame *frame) {
  if ((FDCAN_IR & FDCAN_IR_RF0L) != 0u) {
    counters.rx_overflow++;
    FDCAN_IR = FDCAN_IR_RF0L;
  }
  for (;;) {
    uint32_t s = FDCAN_RXF0S;
    if ((s & FDCAN_RXF0S_F0FL_MASK) == 0u) return false;
    uint32_t gi = (s & FDCAN_RXF0S_F0GI_MASK) >> FDCAN_RXF0S_F0GI_SHIFT;
    uint32_t el = FDCAN_RAM_RXFIFO0 + gi * FDCAN_RAM_ELEMENT_BYTES;
    uint32_t r0 = REG32(el);
    uint32_t r1 = REG32(el + 4u);
    bool usable = (r0 & (1u << 30)) == 0u && (r0 & (1u << 29)) == 0u; /* not XTD, not RTR */
    if (usable) {
      frame->id = (r0 >> 18) & 0x7FFu;
      frame->len = dlc_to_len[(r1 >> 16) & 0xFu];
      for (uint32_t i = 0; i < frame->len; i += 4u) {
        uint32_t w = REG32(el + 8u + i);
        for (uint32_t b = 0; b < 4u && i + b < frame->len; ++b) {
          frame->data[i + b] = (uint8_t)(w >> (8u * b));
        }
      }
    }
    FDCAN_RXF0A = gi;
    if (usable) return true;
  }
}

void foot_hal_can_counters(foot_can_counters *out) { *out = counters; }
