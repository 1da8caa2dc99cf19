/* emu_probe: a small bare-metal program for the emulator's tests (not the foot firmware).
 * It brings up the clock tree, GPIO, SPI1/SPI2, FDCAN1, SysTick, DWT and IWDG the way
 * firmware/BOARD.md describes, then every 1 ms tick (wfi between ticks):
 *   - reads WHO_AM_I and the accelerometer of both MPU-9250s (SPI1, CS PA4 / PA3),
 *   - reads the ADS131M06 when DRDY (PB11) is low (SPI2, CS PB12) after a reset pulse on PB10,
 *   - every 10 ticks sends a status frame (ID 0x7A0, CAN FD with BRS, 32 bytes),
 *   - serves commands received in FIFO 0 (IDs 0x120..0x12F):
 *       0xDE hang (stop kicking the watchdog), 0x5E reboot (SYSRESETREQ),
 *       0xF1 erase + program a double word at 0x0804_0000 and report FLASH_SR (ID 0x7A1),
 *       0xD3 read 15 bytes from the sole IMU (WHO_AM_I on) by DMA, asleep in wfi until the
 *            RX channel's interrupt is pending, and report what it saw (ID 0x7A3),
 *       0x5C run a function copied into SRAM, rewrite its immediate, run it again, and
 *            report both results (ID 0x7A4: 0x11 then 0x22 when the rewrite is seen),
 *       0x58 jump into the peripheral region (execute-never: the core must fault),
 *       0xC7 run the cycle micro-benchmarks of cycle_bench.S and report their counts (ID 0x7A5),
 *       anything else: echoed back on ID 0x7A2. */
#include <stdint.h>

#define REG(a) (*(volatile uint32_t *)(a))
#define REG8(a) (*(volatile uint8_t *)(a))

#define RCC 0x40021000u
#define GPIOA 0x48000000u
#define GPIOB 0x48000400u
#define SPI1 0x40013000u
#define SPI2 0x40003800u
#define FDCAN 0x40006400u
#define CANRAM 0x4000A400u
#define IWDG 0x40003000u
#define FLASHC 0x40022000u
#define DMA1 0x40020000u
#define DMAMUX 0x40020800u
#define NVIC_ISPR0 0xE000E200u
#define NVIC_ICPR0 0xE000E280u

extern uint32_t _sdata, _edata, _ldata, _sbss, _ebss, _estack;
void reset_handler(void);
int main(void);

__attribute__((section(".vectors"), used)) static const void *vectors[16] = {&_estack, (void *)reset_handler};

void reset_handler(void) {
  __asm volatile("cpsid i");
  uint32_t *src = &_ldata;
  for (uint32_t *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (uint32_t *dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  main();
  for (;;) {
  }
}

static volatile uint32_t ticks;
static volatile int hang;

static void wait_tick(void) {
  while (!(REG(0xE000E010) & (1u << 16))) {
    __asm volatile("wfi");
    REG(0xE000ED04) = 1u << 25;
  }
  ticks++;
}

static void gpio_mode(uint32_t port, int pin, uint32_t mode) {
  REG(port) = (REG(port) & ~(3u << (2 * pin))) | (mode << (2 * pin));
}
static void gpio_af(uint32_t port, int pin, uint32_t af) {
  volatile uint32_t *afr = (volatile uint32_t *)(port + (pin < 8 ? 0x20u : 0x24u));
  int s = 4 * (pin % 8);
  *afr = (*afr & ~(0xFu << s)) | (af << s);
  gpio_mode(port, pin, 2);
}
static void pin(uint32_t port, int p, int high) { REG(port + 0x18) = high ? (1u << p) : (1u << (p + 16)); }

static uint8_t spi_byte(uint32_t spi, uint8_t out) {
  while (!(REG(spi + 8) & 2u)) {
  }
  REG8(spi + 0x0C) = out;
  while (!(REG(spi + 8) & 1u)) {
  }
  return REG8(spi + 0x0C);
}
static void spi_xfer(uint32_t spi, uint32_t cs_port, int cs, const uint8_t *tx, uint8_t *rx, int n) {
  pin(cs_port, cs, 0);
  for (int i = 0; i < n; ++i) rx[i] = spi_byte(spi, tx[i]);
  while (REG(spi + 8) & (1u << 7)) {
  }
  pin(cs_port, cs, 1);
}

static void clocks(void) {
  REG(RCC + 0x00) |= 1u << 16;
  while (!(REG(RCC + 0x00) & (1u << 17))) {
  }
  REG(RCC + 0x0C) = 0x01105513u;
  REG(RCC + 0x00) |= 1u << 24;
  while (!(REG(RCC + 0x00) & (1u << 25))) {
  }
  REG(RCC + 0x58) |= 1u << 28;    /* PWREN */
  REG(0x40007080u) &= ~(1u << 8); /* PWR_CR5.R1MODE = 0: range 1 boost */
  while (REG(0x40007014u) & (1u << 10)) {
  } /* PWR_SR2.VOSF */
  REG(FLASHC + 0x00) = 4u | (1u << 8) | (1u << 9) | (1u << 10);
  REG(RCC + 0x08) = (REG(RCC + 0x08) & ~3u) | 3u;
  while (((REG(RCC + 0x08) >> 2) & 3u) != 3u) {
  }
  REG(RCC + 0x88) = 1u << 24;
  REG(RCC + 0x4C) |= 7u;
  REG(RCC + 0x58) |= (1u << 14) | (1u << 25);
  REG(RCC + 0x60) |= 1u << 12;
}

static void can_init(void) {
  REG(FDCAN + 0x18) |= 1u;
  while (!(REG(FDCAN + 0x18) & 1u)) {
  }
  REG(FDCAN + 0x18) |= 2u;
  REG(FDCAN + 0x18) |= (1u << 8) | (1u << 9);
  REG(FDCAN + 0x1C) = 0x42008621u;
  REG(FDCAN + 0x0C) = 0x00801A55u;
  for (uint32_t a = 0; a < 0x350; a += 4) REG(CANRAM + a) = 0;
  /* filter 0: classic id/mask, FIFO 0, ids 0x120..0x12F */
  REG(CANRAM + 0) = (2u << 30) | (1u << 27) | (0x120u << 16) | 0x7F0u;
  REG(FDCAN + 0x80) = (1u << 16) | (2u << 4) | (2u << 2) | 3u;
  REG(FDCAN + 0x18) &= ~1u;
  while (REG(FDCAN + 0x18) & 1u) {
  }
}

static void can_send(uint32_t id, const uint8_t *data, uint32_t dlc, uint32_t len) {
  if (REG(FDCAN + 0xC4) & (1u << 21)) return; /* TX FIFO full */
  uint32_t put = (REG(FDCAN + 0xC4) >> 16) & 3u;
  uint32_t el = CANRAM + 0x278 + put * 72;
  REG(el) = id << 18;
  REG(el + 4) = (dlc << 16) | (1u << 21) | (1u << 20);
  for (uint32_t i = 0; i < len; i += 4) {
    uint32_t w = 0;
    for (uint32_t b = 0; b < 4 && i + b < len; ++b) w |= (uint32_t)data[i + b] << (8 * b);
    REG(el + 8 + i) = w;
  }
  REG(FDCAN + 0xCC) = 1u << put;
}

static uint32_t flash_test(const uint8_t *d) {
  REG(FLASHC + 0x08) = 0x45670123u;
  REG(FLASHC + 0x08) = 0xCDEF89ABu;
  REG(FLASHC + 0x10) = 0xC3FBu;
  REG(FLASHC + 0x14) = (1u << 1) | (1u << 11); /* PER, BKER, page 0 of bank 2 */
  REG(FLASHC + 0x14) |= 1u << 16;
  while (REG(FLASHC + 0x10) & (1u << 16)) {
  }
  REG(FLASHC + 0x14) = 1u; /* PG */
  uint32_t lo = d[1] | d[2] << 8 | d[3] << 16 | (uint32_t)d[4] << 24;
  uint32_t hi = d[5] | d[6] << 8 | d[7] << 16 | (uint32_t)d[8] << 24;
  REG(0x08040000u) = lo;
  REG(0x08040004u) = hi;
  while (REG(FLASHC + 0x10) & (1u << 16)) {
  }
  uint32_t sr = REG(FLASHC + 0x10);
  REG(FLASHC + 0x14) = 1u << 31;
  return sr;
}

static void put32(uint8_t *p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = (uint8_t)(v >> (8 * i));
}

static const uint8_t dma_tx[15] = {0xF5}; /* WHO_AM_I read, burst on: the DMA reads flash */
static uint8_t dma_rx[15];

/* RM0440's SPI + DMA sequence on SPI1 (DMA1 channel 1 = SPI1_RX, channel 2 = SPI1_TX), with
 * PRIMASK set and no handlers: wfi until DMA1_Channel1 (IRQ 11) is pending in the NVIC. */
static void dma_test(void) {
  REG(RCC + 0x48) |= 5u; /* DMA1EN, DMAMUX1EN */
  REG(DMAMUX + 0x00) = 10u;
  REG(DMAMUX + 0x04) = 11u;
  REG(DMA1 + 0x10) = SPI1 + 0x0Cu;
  REG(DMA1 + 0x14) = (uint32_t)dma_rx;
  REG(DMA1 + 0x0C) = 15u;
  REG(DMA1 + 0x24) = SPI1 + 0x0Cu;
  REG(DMA1 + 0x28) = (uint32_t)dma_tx;
  REG(DMA1 + 0x20) = 15u;
  REG(0xE000E100) = 1u << 11; /* ISER: DMA1_Channel1 */
  pin(GPIOA, 4, 0);
  REG(SPI1 + 4) |= 1u;                           /* RXDMAEN */
  REG(DMA1 + 0x08) = (1u << 7) | (1u << 1) | 1u; /* MINC, TCIE, EN */
  REG(DMA1 + 0x1C) = (1u << 7) | (1u << 4) | 1u; /* MINC, DIR (memory to SPI), EN */
  const uint32_t t0 = REG(0xE0001004);
  REG(SPI1 + 4) |= 2u; /* TXDMAEN: the transfer starts */
  uint32_t sleeps = 0;
  while (!(REG(NVIC_ISPR0) & (1u << 11))) {
    __asm volatile("wfi");
    sleeps++;
  }
  const uint32_t t1 = REG(0xE0001004);
  const uint32_t isr = REG(DMA1);
  while (REG(SPI1 + 8) & ((3u << 11) | (1u << 7))) {
  } /* FTLVL = 0, BSY = 0 */
  pin(GPIOA, 4, 1);
  REG(DMA1 + 0x08) &= ~1u;
  REG(DMA1 + 0x1C) &= ~1u;
  REG(SPI1 + 4) &= ~3u;
  REG(NVIC_ICPR0) = 1u << 11; /* TCIF1 & TCIE still assert the line: pending again */
  const uint32_t repended = REG(NVIC_ISPR0) & (1u << 11);
  REG(DMA1 + 0x04) = 0x11u; /* CGIF1, CGIF2 */
  REG(NVIC_ICPR0) = 1u << 11;
  const uint32_t cleared = REG(NVIC_ISPR0) & (1u << 11);
  REG(0xE000E180) = 1u << 11; /* ICER */
  static uint8_t out[64];     /* (static: no memset in this libc-free build) */
  for (int i = 0; i < 15; ++i) out[i] = dma_rx[i];
  put32(out + 16, t1 - t0);
  put32(out + 20, isr);
  put32(out + 24, sleeps);
  out[28] = repended != 0;
  out[29] = cleared != 0;
  out[30] = (uint8_t)REG(DMA1 + 0x0C);
  can_send(0x7A3, out, 15, 64);
}

/* Code in SRAM: `movs r0, #imm; bx lr`, run, patched, run again. */
static uint16_t sram_code[2] __attribute__((aligned(4)));

static void sram_code_test(void) {
  typedef uint32_t (*fn_t)(void);
  fn_t fn = (fn_t)((uintptr_t)sram_code | 1u);
  sram_code[0] = 0x2011u; /* movs r0, #0x11 */
  sram_code[1] = 0x4770u; /* bx lr */
  __asm volatile("dsb\n isb" ::: "memory");
  uint32_t first = fn();
  sram_code[0] = 0x2022u; /* movs r0, #0x22 */
  __asm volatile("dsb\n isb" ::: "memory");
  uint32_t second = fn();
  uint8_t out[8] = {(uint8_t)first, (uint8_t)second};
  can_send(0x7A4, out, 8, 8);
}

/* cycle_bench.S */
uint32_t cb_nops256(volatile uint32_t *cyccnt);
uint32_t cb_nops1024(volatile uint32_t *cyccnt);
uint32_t cb_loop(volatile uint32_t *cyccnt, uint32_t passes);
uint32_t cb_bus(volatile uint32_t *cyccnt, volatile uint32_t *reg);

/* One FLASH_ACR write per call (the emulator's silicon model reads ACR per executed block). */
__attribute__((noinline)) static void acr_write(uint32_t v) {
  REG(FLASHC + 0x00) = v;
  __asm volatile("dsb\n isb" ::: "memory");
}

/* RM0440: ICRST/DCRST empty the caches, written while the caches are disabled. */
static void flush_flash_caches(void) {
  const uint32_t acr = REG(FLASHC + 0x00);
  acr_write(acr & ~((1u << 9) | (1u << 10)));
  acr_write((acr & ~((1u << 9) | (1u << 10))) | (1u << 11) | (1u << 12));
  acr_write(acr & ~((1u << 9) | (1u << 10) | (1u << 11) | (1u << 12)));
  acr_write(acr);
}

static void cycle_bench(void) {
  volatile uint32_t *cyccnt = (volatile uint32_t *)0xE0001004u;
  static uint8_t out[64];
  uint32_t n[9];
  flush_flash_caches();
  n[0] = cb_nops256(cyccnt); /* cold: every line missed */
  n[1] = cb_nops256(cyccnt); /* warm: all in the instruction cache */
  flush_flash_caches();
  n[2] = cb_nops1024(cyccnt);
  n[3] = cb_nops1024(cyccnt); /* larger than the cache: missed again */
  flush_flash_caches();
  n[4] = cb_loop(cyccnt, 100);
  n[5] = cb_loop(cyccnt, 100);
  (void)cb_bus(cyccnt, (volatile uint32_t *)(SPI1 + 0x08));
  n[6] = cb_bus(cyccnt, (volatile uint32_t *)(SPI1 + 0x08));  /* APB2: SPI1_SR */
  n[7] = cb_bus(cyccnt, (volatile uint32_t *)(GPIOA + 0x10)); /* AHB2: GPIOA_IDR */
  n[8] = REG(FLASHC + 0x00);
  for (int i = 0; i < 9; ++i) put32(out + 4 * i, n[i]);
  can_send(0x7A5, out, 15, 64);
}

static void serve_rx(void) {
  while (REG(FDCAN + 0x90) & 0xFu) {
    uint32_t get = (REG(FDCAN + 0x90) >> 8) & 3u;
    uint32_t el = CANRAM + 0xB0 + get * 72;
    uint8_t d[64];
    for (uint32_t i = 0; i < 64; i += 4) {
      uint32_t w = REG(el + 8 + i);
      for (uint32_t b = 0; b < 4; ++b) d[i + b] = (uint8_t)(w >> (8 * b));
    }
    uint32_t dlc = (REG(el + 4) >> 16) & 0xFu;
    REG(FDCAN + 0x94) = get;
    if (d[0] == 0xDE) {
      hang = 1;
    } else if (d[0] == 0x5E) {
      REG(0xE000ED0C) = 0x05FA0004u;
    } else if (d[0] == 0xD3) {
      dma_test();
    } else if (d[0] == 0x5C) {
      sram_code_test();
    } else if (d[0] == 0xC7) {
      cycle_bench();
    } else if (d[0] == 0x58) {
      ((void (*)(void))(SPI1 | 1u))(); /* SPI1's registers as code */
    } else if (d[0] == 0xF1) {
      uint32_t sr = flash_test(d);
      uint8_t out[8] = {(uint8_t)sr, (uint8_t)(sr >> 8), (uint8_t)(sr >> 16), (uint8_t)(sr >> 24)};
      can_send(0x7A1, out, 8, 8);
    } else {
      can_send(0x7A2, d, dlc, dlc <= 8 ? dlc : 64);
    }
  }
}

int main(void) {
  REG(0xE000ED88) |= 0xFu << 20;
  clocks();
  REG(0xE000EDFC) |= 1u << 24;
  REG(0xE0001004) = 0;
  REG(0xE0001000) |= 1u;
  pin(GPIOA, 3, 1);
  pin(GPIOA, 4, 1);
  pin(GPIOB, 10, 1);
  pin(GPIOB, 12, 1);
  gpio_mode(GPIOA, 3, 1);
  gpio_mode(GPIOA, 4, 1);
  gpio_mode(GPIOB, 10, 1);
  gpio_mode(GPIOB, 12, 1);
  gpio_mode(GPIOB, 11, 0);
  for (int p = 5; p <= 7; ++p) gpio_af(GPIOA, p, 5);
  for (int p = 13; p <= 15; ++p) gpio_af(GPIOB, p, 5);
  gpio_af(GPIOA, 11, 9);
  gpio_af(GPIOA, 12, 9);
  REG(SPI1 + 4) = (7u << 8) | (1u << 12);
  REG(SPI1 + 0) = 3u | (1u << 2) | (7u << 3) | (1u << 8) | (1u << 9) | (1u << 6);
  REG(SPI2 + 4) = (7u << 8) | (1u << 12);
  REG(SPI2 + 0) = 1u | (1u << 2) | (3u << 3) | (1u << 8) | (1u << 9) | (1u << 6);
  REG(0xE000E014) = 169999u;
  REG(0xE000E018) = 0;
  REG(0xE000E010) = 7u;
  REG(IWDG) = 0xCCCCu;
  REG(IWDG) = 0x5555u;
  REG(IWDG + 4) = 3u;
  REG(IWDG + 8) = 50u;
  while (REG(IWDG + 0x0C)) {
  }
  REG(IWDG) = 0xAAAAu;
  can_init();
  const uint32_t reset_flags = REG(RCC + 0x94) >> 24;
  REG(RCC + 0x94) |= 1u << 23;
  uint8_t who[2] = {0, 0};
  uint16_t adc_ack = 0;
  uint32_t adc_frames = 0;
  int16_t accel[3] = {0, 0, 0};
  pin(GPIOB, 10, 0);
  wait_tick();
  pin(GPIOB, 10, 1);
  for (;;) {
    wait_tick();
    if (!hang)
      REG(IWDG) = 0xAAAAu;
    else
      for (;;) {
      }
    const uint32_t t0 = REG(0xE0001004);
    uint8_t tx[15] = {0xF5, 0}, rx[15];
    spi_xfer(SPI1, GPIOA, 4, tx, rx, 2);
    who[0] = rx[1];
    spi_xfer(SPI1, GPIOA, 3, tx, rx, 2);
    who[1] = rx[1];
    tx[0] = 0xBB;
    spi_xfer(SPI1, GPIOA, 4, tx, rx, 7);
    for (int i = 0; i < 3; ++i) accel[i] = (int16_t)(rx[1 + 2 * i] << 8 | rx[2 + 2 * i]);
    if (!(REG(GPIOB + 0x10) & (1u << 11)) || ticks == 2) {
      uint8_t atx[24] = {0}, arx[24];
      spi_xfer(SPI2, GPIOB, 12, atx, arx, 24);
      if (ticks == 2)
        adc_ack = (uint16_t)(arx[0] << 8 | arx[1]);
      else
        adc_frames++;
    }
    serve_rx();
    if (ticks % 10 == 0) {
      const uint32_t busy = REG(0xE0001004) - t0;
      uint8_t f[32] = {0};
      for (int i = 0; i < 4; ++i) f[i] = (uint8_t)(ticks >> (8 * i));
      f[4] = who[0];
      f[5] = who[1];
      f[6] = (uint8_t)adc_ack;
      f[7] = (uint8_t)(adc_ack >> 8);
      for (int i = 0; i < 3; ++i) {
        f[8 + 2 * i] = (uint8_t)accel[i];
        f[9 + 2 * i] = (uint8_t)(accel[i] >> 8);
      }
      f[14] = (uint8_t)reset_flags;
      for (int i = 0; i < 4; ++i) f[16 + i] = (uint8_t)(adc_frames >> (8 * i));
      for (int i = 0; i < 4; ++i) f[20 + i] = (uint8_t)(busy >> (8 * i));
      can_send(0x7A0, f, 13, 32);
    }
  }
}
