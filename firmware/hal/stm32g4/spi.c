/* stm32g4 port: SPI1 (both MPU-9250s, mode 3) and SPI2 (ADS131M06, mode 1), polled through
 * the 8-bit FIFOs as on silicon: a byte is written when TXE is set, read when RXNE is set,
 * and the chip select is released only after BSY drops. Up to four bytes are in flight per
 * bus (shift register + TX FIFO), so bytes go out back to back.
 * A transfer started with foot_hal_spi_start() runs "in the background": every poll loop of
 * the other bus also services it, so the ADC frame on SPI2 shifts while the IMUs are read
 * on SPI1, and the two buses' byte times overlap instead of adding up. */
#include "foot/hal.h"
#include "regs.h"
#include "stm32g4_internal.h"

/* Polls without any progress before a transfer is declared dead. One byte at 664 kHz is
 * 2,050 core cycles, a poll a handful: 20,000 polls is far beyond a healthy byte. */
#define SPI_STALL_POLLS 20000u
/* Bytes written but not yet read back: the shift register plus three in the TX FIFO (TXE
 * stays set up to half full); the 4-byte RX FIFO holds all of them, so a transfer left
 * alone for 4 byte times (foot_hal_spi_poll) never overruns. */
#define SPI_MAX_IN_FLIGHT 4u

typedef struct {
  bool active;
  foot_spi_device dev;
  const uint8_t *tx;
  uint8_t *rx;
  size_t len, sent, received;
} spi_job;

static spi_job jobs[2]; /* [0] SPI1, [1] SPI2 */
static uint32_t spi1_br = SPI_BR_DIV256;

static uint32_t base_of(unsigned bus) { return bus == 0u ? SPI1_BASE : SPI2_BASE; }
static unsigned bus_of(foot_spi_device dev) { return dev == FOOT_SPI_ADC ? 1u : 0u; }

static void cs_write(foot_spi_device dev, bool high) {
  uint32_t port = GPIOA_BASE, bit;
  switch (dev) {
    case FOOT_SPI_IMU_SOLE: bit = 4; break;
    case FOOT_SPI_IMU_SHANK: bit = 3; break;
    default: port = GPIOB_BASE; bit = 12; break;
  }
  GPIO_BSRR(port) = high ? (1u << bit) : (1u << (bit + 16u));
}

static bool wait_flag(uint32_t base, uint32_t mask, uint32_t value) {
  for (uint32_t i = 0; i < SPI_STALL_POLLS; ++i) {
    if ((SPI_SR(base) & mask) == value) return true;
  }
  return false;
}

static void spi_configure(uint32_t base, uint32_t mode_bits, uint32_t br) {
  SPI_CR1(base) = 0;
  SPI_CR2(base) = SPI_CR2_DS_8BIT | SPI_CR2_FRXTH; /* RXNE at one byte in the RX FIFO */
  SPI_CR1(base) = mode_bits | SPI_CR1_MSTR | SPI_CR1_SSM | SPI_CR1_SSI | (br << SPI_CR1_BR_SHIFT);
  SPI_CR1(base) |= SPI_CR1_SPE;
}

void foot_stm32g4_spi_init(void) {
  jobs[0].active = jobs[1].active = false;
  spi1_br = SPI_BR_DIV256;
  spi_configure(SPI1_BASE, SPI_CR1_CPOL | SPI_CR1_CPHA, spi1_br);
  spi_configure(SPI2_BASE, SPI_CR1_CPHA, SPI_BR_DIV16);
}

/* RM0440 disable procedure: wait until the TX FIFO is empty and BSY is low, clear SPE,
 * then drain the RX FIFO; only then may BR change. */
static foot_hal_status spi1_set_speed(uint32_t br) {
  if (br == spi1_br) return FOOT_HAL_OK;
  if (!wait_flag(SPI1_BASE, SPI_SR_FTLVL_MASK | SPI_SR_BSY, 0u)) return FOOT_HAL_TIMEOUT;
  SPI_CR1(SPI1_BASE) &= ~SPI_CR1_SPE;
  for (uint32_t i = 0; i < 4u && (SPI_SR(SPI1_BASE) & SPI_SR_FRLVL_MASK) != 0u; ++i) {
    (void)SPI_DR8(SPI1_BASE);
  }
  SPI_CR1(SPI1_BASE) = (SPI_CR1(SPI1_BASE) & ~SPI_CR1_BR_MASK) | (br << SPI_CR1_BR_SHIFT);
  SPI_CR1(SPI1_BASE) |= SPI_CR1_SPE;
  spi1_br = br;
  return FOOT_HAL_OK;
}

/* Where a transfer stands; finish() keeps both buses' cursors in locals (registers) while it
 * polls, so a poll costs a few loads and no stores to RAM besides the received bytes. */
typedef struct {
  const uint8_t *tx;
  uint8_t *rx;
  size_t len, sent, received;
} spi_cursor;

static inline __attribute__((always_inline)) spi_cursor cursor_of(const spi_job *j) {
  return (spi_cursor){j->tx, j->rx, j->active ? j->len : 0u, j->sent, j->received};
}

/* One look at the status register: drain a received byte, feed the next one. */
static inline __attribute__((always_inline)) bool step(uint32_t base, spi_cursor *c) {
  uint32_t sr = SPI_SR(base);
  bool progress = false;
  if ((sr & SPI_SR_RXNE) != 0u && c->received < c->sent) {
    uint8_t b = SPI_DR8(base);
    if (c->rx != NULL) c->rx[c->received] = b;
    c->received++;
    progress = true;
  }
  if ((sr & SPI_SR_TXE) != 0u && c->sent < c->len && c->sent - c->received < SPI_MAX_IN_FLIGHT) {
    SPI_DR8(base) = c->tx != NULL ? c->tx[c->sent] : 0u;
    c->sent++;
    progress = true;
  }
  return progress;
}

static void service(unsigned bus) {
  spi_job *j = &jobs[bus];
  if (!j->active) return;
  spi_cursor c = cursor_of(j);
  const uint32_t base = base_of(bus);
  while (step(base, &c)) {
  } /* drain what has arrived, fill the FIFO */
  j->sent = c.sent;
  j->received = c.received;
}

static foot_hal_status begin(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx,
                             uint8_t *rx, size_t len) {
  if (dev >= FOOT_SPI_DEVICE_COUNT) return FOOT_HAL_BAD_ARG;
  unsigned bus = bus_of(dev);
  if (jobs[bus].active) return FOOT_HAL_BUSY;
  if (bus == 0u) {
    foot_hal_status st = spi1_set_speed(speed == FOOT_SPI_FAST ? SPI_BR_DIV16 : SPI_BR_DIV256);
    if (st != FOOT_HAL_OK) return st;
  }
  jobs[bus] = (spi_job){true, dev, tx, rx, len, 0u, 0u};
  cs_write(dev, false);
  return FOOT_HAL_OK;
}

/* Runs bus's job to completion, servicing the other bus's background job meanwhile (an
 * inactive job has length 0, so its steps only read SR). */
static foot_hal_status finish(unsigned bus) {
  spi_job *j = &jobs[bus];
  if (!j->active) return FOOT_HAL_OK;
  spi_job *other = &jobs[1u - bus];
  const uint32_t base = base_of(bus), other_base = base_of(1u - bus);
  spi_cursor c = cursor_of(j), o = cursor_of(other);
  foot_hal_status status = FOOT_HAL_OK;
  uint32_t stalled = 0;
  while (c.received < c.len) {
    bool progress = step(base, &c);
    if (o.received < o.len) (void)step(other_base, &o);
    stalled = progress ? 0u : stalled + 1u;
    if (stalled > SPI_STALL_POLLS) {
      status = FOOT_HAL_TIMEOUT;
      break;
    }
  }
  j->sent = c.sent;
  j->received = c.received;
  if (other->active) {
    other->sent = o.sent;
    other->received = o.received;
  }
  if (!wait_flag(base, SPI_SR_BSY, 0u) && status == FOOT_HAL_OK) status = FOOT_HAL_TIMEOUT;
  cs_write(j->dev, true);
  j->active = false;
  if (status != FOOT_HAL_OK) {
    /* Drop whatever is left in the RX FIFO so the next transfer starts aligned. */
    for (uint32_t i = 0; i < 4u && (SPI_SR(base) & SPI_SR_FRLVL_MASK) != 0u; ++i) {
      (void)SPI_DR8(base);
    }
  }
  return status;
}

foot_hal_status foot_hal_spi_transfer(foot_spi_device dev, foot_spi_speed speed,
                                      const uint8_t *tx, uint8_t *rx, size_t len) {
  foot_hal_status st = begin(dev, speed, tx, rx, len);
  return st == FOOT_HAL_OK ? finish(bus_of(dev)) : st;
}

foot_hal_status foot_hal_spi_start(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx,
                                   uint8_t *rx, size_t len) {
  foot_hal_status st = begin(dev, speed, tx, rx, len);
  if (st == FOOT_HAL_OK) service(bus_of(dev)); /* first byte out right away */
  return st;
}

void foot_hal_spi_poll(void) {
  service(0u);
  service(1u);
}

foot_hal_status foot_hal_spi_wait(foot_spi_device dev) {
  if (dev >= FOOT_SPI_DEVICE_COUNT) return FOOT_HAL_BAD_ARG;
  return finish(bus_of(dev));
}
