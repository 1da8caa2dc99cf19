/* stm32g4 port: SPI1 (both MPU-9250s, mode 3) and SPI2 (ADS131M06, mode 1), every transfer
 * moved by DMA1 (RM0440 39.4.9 "Communication using DMA"): one channel feeds MOSI bytes
 * from memory into the TX FIFO while TXE is set, another empties the RX FIFO into memory
 * on each RXNE, so bytes go out back to back with no CPU work per byte. A wait sleeps in
 * wfi until the RX channel's transfer-complete interrupt is pending (PRIMASK is set, so no
 * handler runs: an enabled, pending interrupt only wakes the core), and the cycles spent
 * asleep are counted so the tick's CPU load excludes them (foot_hal_sleep_cycles).
 *
 * Channels (DMAMUX1 channel x drives DMA1 channel x + 1):
 *   SPI1 RX -> DMA1 ch1, SPI1 TX -> ch2, SPI2 RX -> ch3, SPI2 TX -> ch4.
 * A transfer started with foot_hal_spi_start() runs on its own until foot_hal_spi_wait(),
 * so the ADC frame on SPI2 shifts while the IMUs are read on SPI1. */
#include "foot/hal.h"
#include "regs.h"
#include "stm32g4_internal.h"

/* A transfer may take twice its byte time plus this before it is declared dead (100 us);
 * the check runs whenever the core wakes, at the latest on the next SysTick. */
#define SPI_TIMEOUT_MARGIN_CYCLES 17000u
/* BSY/FIFO polls after the last byte arrived (the last SCK edge is already past). */
#define SPI_IDLE_POLLS 20000u

/* Everything a transfer needs about its bus, worked out at compile time: the per-tick path
 * then only loads constants (the channel registers CCR, CNDTR, CPAR, CMAR are consecutive). */
typedef struct {
  uint32_t spi_base;
  volatile uint32_t *rx, *tx; /* the RX and TX channels' CCR */
  uint32_t rx_done;           /* ISR: RX TCIF */
  uint32_t failed;            /* ISR: TEIF of either channel */
  uint32_t flags;             /* IFCR: CGIF of both channels */
  uint32_t irqs, other_irqs;  /* NVIC bits of this bus's channels and of the other bus's */
} spi_bus;

#define CHANNEL(ch) (&DMA_CCR(ch))
#define BUS_IRQS(rx, tx) ((1u << IRQ_DMA1_CH(rx)) | (1u << IRQ_DMA1_CH(tx)))
#define BUS(base, rx, tx, orx, otx)                                                             \
  {                                                                                             \
    (base), CHANNEL(rx), CHANNEL(tx), DMA_FLAG_TCIF(rx), DMA_FLAG_TEIF(rx) | DMA_FLAG_TEIF(tx), \
        DMA_FLAG_GIF(rx) | DMA_FLAG_GIF(tx), BUS_IRQS(rx, tx), BUS_IRQS(orx, otx)               \
  }
static const spi_bus buses[2] = {
    BUS(SPI1_BASE, 1u, 2u, 3u, 4u), /* [0] SPI1: IMUs, DMA1 channels 1 (RX) and 2 (TX) */
    BUS(SPI2_BASE, 3u, 4u, 1u, 2u), /* [1] SPI2: ADC, channels 3 and 4 */
};
enum { CCR = 0, CNDTR = 1, CPAR = 2, CMAR = 3 }; /* word offsets from a channel's CCR */

typedef struct {
  bool active;
  foot_spi_device dev;
  size_t len;
  uint32_t timeout_cycles; /* counted from the start of the wait */
} spi_job;

static spi_job jobs[2];
static uint32_t spi1_br = SPI_BR_DIV256;
static uint32_t slept_cycles;
static uint32_t nvic_enabled; /* which bus's channel interrupts are enabled in the NVIC */
/* MOSI filler when the caller sends no data, sink when it wants no answer: the channel
 * then runs with memory increment off on this one byte. */
static const uint8_t tx_filler = 0u;
static uint8_t rx_sink;

static unsigned bus_of(foot_spi_device dev) { return dev == FOOT_SPI_ADC ? 1u : 0u; }

static void cs_write(foot_spi_device dev, bool high) {
  uint32_t port = GPIOA_BASE, bit;
  switch (dev) {
    case FOOT_SPI_IMU_SOLE: bit = 4; break;
    case FOOT_SPI_IMU_SHANK: bit = 3; break;
    default:
      port = GPIOB_BASE;
      bit = 12;
      break;
  }
  GPIO_BSRR(port) = high ? (1u << bit) : (1u << (bit + 16u));
}

static bool wait_flag(uint32_t base, uint32_t mask, uint32_t value) {
  for (uint32_t i = 0; i < SPI_IDLE_POLLS; ++i) {
    if ((SPI_SR(base) & mask) == value) return true;
  }
  return false;
}

static void drain_rx_fifo(uint32_t base) {
  for (uint32_t i = 0; i < 4u && (SPI_SR(base) & SPI_SR_FRLVL_MASK) != 0u; ++i) {
    (void)SPI_DR8(base);
  }
}

/* Both DMA requests stay enabled: every transfer is a DMA transfer, and a request only
 * moves data while its channel is enabled. RM0440 39.4.9 lists RXDMAEN, channels, TXDMAEN,
 * then SPE, and clears the enables last when closing; keeping the enables (and SPE) set is
 * a deliberate shortcut that keeps the part of that order which matters: the RX channel is
 * always enabled before the TX channel, so no byte goes out before its answer has a place
 * to go, and the first byte leaves when the TX channel is enabled. */
static void spi_configure(uint32_t base, uint32_t mode_bits, uint32_t br) {
  SPI_CR1(base) = 0;
  SPI_CR2(base) = SPI_CR2_DS_8BIT | SPI_CR2_FRXTH | SPI_CR2_RXDMAEN | SPI_CR2_TXDMAEN;
  SPI_CR1(base) = mode_bits | SPI_CR1_MSTR | SPI_CR1_SSM | SPI_CR1_SSI | (br << SPI_CR1_BR_SHIFT);
  SPI_CR1(base) |= SPI_CR1_SPE;
}

void foot_stm32g4_spi_init(void) {
  jobs[0].active = jobs[1].active = false;
  spi1_br = SPI_BR_DIV256;
  spi_configure(SPI1_BASE, SPI_CR1_CPOL | SPI_CR1_CPHA, spi1_br);
  spi_configure(SPI2_BASE, SPI_CR1_CPHA, SPI_BR_DIV16);
  for (unsigned i = 0; i < 2u; ++i) {
    const spi_bus *b = &buses[i];
    b->rx[CCR] = 0;
    b->tx[CCR] = 0;
    DMA_IFCR = b->flags;
    b->rx[CPAR] = b->spi_base + 0x0Cu; /* DR; kept while the channel is off */
    b->tx[CPAR] = b->spi_base + 0x0Cu;
  }
  DMAMUX1_CCR(0u) = DMAMUX_REQ_SPI1_RX;
  DMAMUX1_CCR(1u) = DMAMUX_REQ_SPI1_TX;
  DMAMUX1_CCR(2u) = DMAMUX_REQ_SPI2_RX;
  DMAMUX1_CCR(3u) = DMAMUX_REQ_SPI2_TX;
  /* A wait enables its bus's channel interrupts in the NVIC so their pending state wakes
   * wfi; they are never taken (PRIMASK). */
  NVIC_ICPR0 = buses[0].irqs | buses[1].irqs;
  NVIC_ICER0 = buses[0].irqs | buses[1].irqs;
  nvic_enabled = 0;
}

/* RM0440 disable procedure: wait until the TX FIFO is empty and BSY is low, clear SPE,
 * then drain the RX FIFO; only then may BR change. */
static foot_hal_status spi1_set_speed(uint32_t br) {
  if (br == spi1_br) return FOOT_HAL_OK;
  if (!wait_flag(SPI1_BASE, SPI_SR_FTLVL_MASK | SPI_SR_BSY, 0u)) return FOOT_HAL_TIMEOUT;
  SPI_CR1(SPI1_BASE) &= ~SPI_CR1_SPE;
  drain_rx_fifo(SPI1_BASE);
  SPI_CR1(SPI1_BASE) = (SPI_CR1(SPI1_BASE) & ~SPI_CR1_BR_MASK) | (br << SPI_CR1_BR_SHIFT);
  SPI_CR1(SPI1_BASE) |= SPI_CR1_SPE;
  spi1_br = br;
  return FOOT_HAL_OK;
}

static uint32_t byte_cycles(unsigned bus) {
  uint32_t br = bus == 0u ? spi1_br : SPI_BR_DIV16;
  return 8u << (br + 1u); /* SCK = PCLK (= SYSCLK) / 2^(BR+1) */
}

static void dma_stop(const spi_bus *b) {
  b->rx[CCR] = 0;
  b->tx[CCR] = 0;
  DMA_IFCR = b->flags;
  /* The IFCR write is buffered on AHB: read ISR back so the flags (and the level-sensitive
   * interrupt line) are down before ICPR, or the line would pend the interrupt again. */
  (void)DMA_ISR;
  NVIC_ICPR0 = b->irqs;
}

static foot_hal_status begin(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx, uint8_t *rx, size_t len) {
  if (dev >= FOOT_SPI_DEVICE_COUNT || len > 0xFFFFu) return FOOT_HAL_BAD_ARG;
  unsigned bus = bus_of(dev);
  if (jobs[bus].active) return FOOT_HAL_BUSY;
  if (bus == 0u) {
    foot_hal_status st = spi1_set_speed(speed == FOOT_SPI_FAST ? SPI_BR_DIV16 : SPI_BR_DIV256);
    if (st != FOOT_HAL_OK) return st;
  }
  const spi_bus *b = &buses[bus];
  jobs[bus] = (spi_job){true, dev, len, (uint32_t)len * 2u * byte_cycles(bus) + SPI_TIMEOUT_MARGIN_CYCLES};
  cs_write(dev, false);
  if (len == 0u) return FOOT_HAL_OK;
  b->rx[CMAR] = rx != NULL ? (uint32_t)(uintptr_t)rx : (uint32_t)(uintptr_t)&rx_sink;
  b->rx[CNDTR] = (uint32_t)len;
  b->rx[CCR] = DMA_CCR_PL_HIGH | (rx != NULL ? DMA_CCR_MINC : 0u) | DMA_CCR_TCIE | DMA_CCR_TEIE | DMA_CCR_EN;
  b->tx[CMAR] = tx != NULL ? (uint32_t)(uintptr_t)tx : (uint32_t)(uintptr_t)&tx_filler;
  b->tx[CNDTR] = (uint32_t)len;
  b->tx[CCR] = DMA_CCR_DIR_FROM_MEMORY | (tx != NULL ? DMA_CCR_MINC : 0u) | DMA_CCR_TEIE |
               DMA_CCR_EN; /* the first byte goes out now */
  return FOOT_HAL_OK;
}

/* Sleeps until the RX channel has written the last byte (or a channel failed). A wake-up
 * for something else (the next SysTick when the loop overran) just checks again; the
 * timeout counts from the start of the wait, which is after the start of the transfer. */
static foot_hal_status wait_received(const spi_bus *b, const spi_job *j) {
  /* Only this bus's channels may wake the core: a transfer on the other bus that is done
   * but not yet waited for keeps its interrupt pending, which would turn every wfi here
   * into a busy loop. Its pending state survives being disabled, so its own wait sees it. */
  if (nvic_enabled != b->irqs) {
    NVIC_ICER0 = b->other_irqs;
    NVIC_ISER0 = b->irqs;
    nvic_enabled = b->irqs;
  }
  uint32_t isr = DMA_ISR;
  if ((isr & b->failed) != 0u) return FOOT_HAL_HW_ERROR;
  if ((isr & b->rx_done) != 0u) return FOOT_HAL_OK;
  const uint32_t start = foot_hal_cycles();
  for (uint32_t now = start;;) {
    __asm volatile("dsb\n wfi" ::: "memory");
    const uint32_t woke = foot_hal_cycles();
    slept_cycles += woke - now;
    now = woke;
    isr = DMA_ISR;
    if ((isr & b->failed) != 0u) return FOOT_HAL_HW_ERROR;
    if ((isr & b->rx_done) != 0u) return FOOT_HAL_OK;
    if (now - start > j->timeout_cycles) return FOOT_HAL_TIMEOUT;
  }
}

static foot_hal_status finish(unsigned bus) {
  spi_job *j = &jobs[bus];
  if (!j->active) return FOOT_HAL_OK;
  const spi_bus *b = &buses[bus];
  foot_hal_status status = j->len > 0u ? wait_received(b, j) : FOOT_HAL_OK;
  if (!wait_flag(b->spi_base, SPI_SR_FTLVL_MASK | SPI_SR_BSY, 0u) && status == FOOT_HAL_OK) {
    status = FOOT_HAL_TIMEOUT;
  }
  dma_stop(b);
  cs_write(j->dev, true);
  j->active = false;
  /* After a failure, let a byte still shifting arrive, then drop what is in the RX FIFO so
   * the next transfer starts aligned. */
  if (status != FOOT_HAL_OK) {
    (void)wait_flag(b->spi_base, SPI_SR_BSY, 0u);
    drain_rx_fifo(b->spi_base);
  }
  return status;
}

foot_hal_status foot_hal_spi_transfer(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx, uint8_t *rx,
                                      size_t len) {
  foot_hal_status st = begin(dev, speed, tx, rx, len);
  return st == FOOT_HAL_OK ? finish(bus_of(dev)) : st;
}

foot_hal_status foot_hal_spi_start(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx, uint8_t *rx,
                                   size_t len) {
  return begin(dev, speed, tx, rx, len);
}

/* Nothing to service: the DMA moves the bytes of a started transfer by itself. */
void foot_hal_spi_poll(void) {}

foot_hal_status foot_hal_spi_wait(foot_spi_device dev) {
  if (dev >= FOOT_SPI_DEVICE_COUNT) return FOOT_HAL_BAD_ARG;
  return finish(bus_of(dev));
}

uint32_t foot_hal_sleep_cycles(void) { return slept_cycles; }
