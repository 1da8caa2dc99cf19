/* stm32g4 port: SPI1 (both MPU-9250s, mode 3) and SPI2 (ADS131M06, mode 1), polled
 * byte by byte through the 8-bit FIFO exactly as on silicon: TXE before each write,
 * RXNE before each read, BSY low before the chip select is released. */
#include "foot/hal.h"
#include "regs.h"
#include "stm32g4_internal.h"

/* One byte at 664 kHz lasts 2,050 core cycles; a poll costs a few cycles. 20,000 polls
 * bound a stuck peripheral to well under a millisecond. */
#define SPI_POLLS 20000u

static uint32_t spi1_br = SPI_BR_DIV256;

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
  for (uint32_t i = 0; i < SPI_POLLS; ++i) {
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

foot_hal_status foot_hal_spi_transfer(foot_spi_device dev, foot_spi_speed speed,
                                      const uint8_t *tx, uint8_t *rx, size_t len) {
  if (dev >= FOOT_SPI_DEVICE_COUNT) return FOOT_HAL_BAD_ARG;
  uint32_t base = dev == FOOT_SPI_ADC ? SPI2_BASE : SPI1_BASE;
  if (base == SPI1_BASE) {
    foot_hal_status st = spi1_set_speed(speed == FOOT_SPI_FAST ? SPI_BR_DIV16 : SPI_BR_DIV256);
    if (st != FOOT_HAL_OK) return st;
  }
  foot_hal_status status = FOOT_HAL_OK;
  cs_write(dev, false);
  for (size_t i = 0; i < len; ++i) {
    if (!wait_flag(base, SPI_SR_TXE, SPI_SR_TXE)) { status = FOOT_HAL_TIMEOUT; break; }
    SPI_DR8(base) = tx != NULL ? tx[i] : 0u;
    if (!wait_flag(base, SPI_SR_RXNE, SPI_SR_RXNE)) { status = FOOT_HAL_TIMEOUT; break; }
    uint8_t b = SPI_DR8(base);
    if (rx != NULL) rx[i] = b;
  }
  if (!wait_flag(base, SPI_SR_BSY, 0u) && status == FOOT_HAL_OK) status = FOOT_HAL_TIMEOUT;
  cs_write(dev, true);
  return status;
}
