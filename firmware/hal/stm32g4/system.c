/* stm32g4 port: clocks, pins, SysTick pacing, DWT time base, watchdog, reset. */
#include "foot/hal.h"
#include "regs.h"
#include "stm32g4_internal.h"

#define SYSTICK_RELOAD (FOOT_SYSCLK_HZ / 1000u - 1u)
#define CYCLES_PER_US (FOOT_SYSCLK_HZ / 1000000u)
#define CYCLES_PER_TICK (FOOT_SYSCLK_HZ / 1000u)
#define READY_POLLS 1000000u

/* Time base from CYCCNT with 32-bit arithmetic only (UDIV is one instruction, a 64-bit
 * division a library call): elapsed cycles since the last read are turned into whole
 * microseconds and the remainder carried. Called at least every tick, far inside the
 * 25 s CYCCNT wrap. */
static uint64_t time_us;
static uint32_t cycles_last;
static uint32_t cycles_rem;
static uint32_t last_tick_cycles;

static void wait_set(volatile uint32_t *reg, uint32_t mask, uint32_t value) {
  /* A clock that never becomes ready leaves the board on HSI16; the watchdog is not yet
   * running, so bounded polling is the only guard against a dead crystal. */
  for (uint32_t i = 0; i < READY_POLLS && (*reg & mask) != value; ++i) {
  }
}

static void clock_init(void) {
  RCC_CR |= RCC_CR_HSEON;
  wait_set(&RCC_CR, RCC_CR_HSERDY, RCC_CR_HSERDY);
  /* 8 MHz / M2 * N85 = 680 MHz VCO; R /2 -> 170 MHz SYSCLK, Q /2 -> 170 MHz FDCAN. */
  RCC_PLLCFGR = RCC_PLLCFGR_PLLSRC_HSE | (1u << RCC_PLLCFGR_PLLM_SHIFT) | (85u << RCC_PLLCFGR_PLLN_SHIFT) |
                RCC_PLLCFGR_PLLQEN | (0u << RCC_PLLCFGR_PLLQ_SHIFT) | RCC_PLLCFGR_PLLREN |
                (0u << RCC_PLLCFGR_PLLR_SHIFT);
  RCC_CR |= RCC_CR_PLLON;
  wait_set(&RCC_CR, RCC_CR_PLLRDY, RCC_CR_PLLRDY);
  /* RM0440 6.1.5, range 1 normal -> boost (needed above 150 MHz): AHB /2 first (the
   * intermediate step RM0440 also asks for when jumping above 80 MHz), R1MODE = 0 and wait
   * for the regulator (VOSF), then wait states (4 WS at 170 MHz), the switch, >= 1 us, AHB /1. */
  RCC_CFGR = (RCC_CFGR & ~RCC_CFGR_HPRE_MASK) | RCC_CFGR_HPRE_DIV2;
  RCC_APB1ENR1 |= RCC_APB1ENR1_PWREN;
  PWR_CR5 &= ~PWR_CR5_R1MODE;
  wait_set(&PWR_SR2, PWR_SR2_VOSF, 0u);
  FLASH_ACR = (FLASH_ACR & ~FLASH_ACR_LATENCY_MASK) | 4u | FLASH_ACR_PRFTEN | FLASH_ACR_ICEN | FLASH_ACR_DCEN;
  wait_set(&FLASH_ACR, FLASH_ACR_LATENCY_MASK, 4u);
  RCC_CFGR = (RCC_CFGR & ~RCC_CFGR_SW_MASK) | RCC_CFGR_SW_PLL;
  wait_set(&RCC_CFGR, RCC_CFGR_SW_MASK << RCC_CFGR_SWS_SHIFT, RCC_CFGR_SW_PLL << RCC_CFGR_SWS_SHIFT);
  /* >= 1 us before the full AHB speed: 64 register reads, each >= 4 core cycles with the
   * loop, are >= 256 cycles (1.5 us at 170 MHz). */
  for (uint32_t i = 0; i < 64u; ++i) (void)RCC_CFGR;
  RCC_CFGR &= ~RCC_CFGR_HPRE_MASK;
  RCC_CCIPR = (RCC_CCIPR & ~RCC_CCIPR_FDCANSEL_MASK) | RCC_CCIPR_FDCANSEL_PLLQ;
  RCC_AHB1ENR |= RCC_AHB1ENR_DMA1EN | RCC_AHB1ENR_DMAMUX1EN | RCC_AHB1ENR_CRCEN;
  RCC_AHB2ENR |= RCC_AHB2ENR_GPIOAEN | RCC_AHB2ENR_GPIOBEN | RCC_AHB2ENR_GPIOCEN;
  RCC_APB2ENR |= RCC_APB2ENR_SPI1EN;
  RCC_APB1ENR1 |= RCC_APB1ENR1_SPI2EN | RCC_APB1ENR1_FDCANEN;
}

static void pin_mode(uint32_t port, uint32_t pin, uint32_t mode, uint32_t af) {
  GPIO_MODER(port) = (GPIO_MODER(port) & ~(3u << (2u * pin))) | (mode << (2u * pin));
  if (mode == GPIO_MODE_AF) {
    /* SPI at 10.6 MHz and CAN FD at 5 Mbit/s need fast edges: OSPEEDR = 0b10 (high). */
    GPIO_OSPEEDR(port) = (GPIO_OSPEEDR(port) & ~(3u << (2u * pin))) | (2u << (2u * pin));
    if (pin < 8u) {
      GPIO_AFRL(port) = (GPIO_AFRL(port) & ~(0xFu << (4u * pin))) | (af << (4u * pin));
    } else {
      uint32_t s = 4u * (pin - 8u);
      GPIO_AFRH(port) = (GPIO_AFRH(port) & ~(0xFu << s)) | (af << s);
    }
  }
}

static void pins_init(void) {
  /* Chip selects and the ADC reset line are driven high (inactive) before they become
   * outputs, so no device sees a spurious select while the pins switch over. */
  GPIO_BSRR(GPIOA_BASE) = (1u << 3) | (1u << 4);
  GPIO_BSRR(GPIOB_BASE) = (1u << 12) | (1u << 10);
  pin_mode(GPIOA_BASE, 3, GPIO_MODE_OUTPUT, 0);
  pin_mode(GPIOA_BASE, 4, GPIO_MODE_OUTPUT, 0);
  pin_mode(GPIOA_BASE, 5, GPIO_MODE_AF, 5);
  pin_mode(GPIOA_BASE, 6, GPIO_MODE_AF, 5);
  pin_mode(GPIOA_BASE, 7, GPIO_MODE_AF, 5);
  pin_mode(GPIOA_BASE, 11, GPIO_MODE_AF, 9);
  pin_mode(GPIOA_BASE, 12, GPIO_MODE_AF, 9);
  pin_mode(GPIOB_BASE, 10, GPIO_MODE_OUTPUT, 0);
  pin_mode(GPIOB_BASE, 11, GPIO_MODE_INPUT, 0);
  pin_mode(GPIOB_BASE, 12, GPIO_MODE_OUTPUT, 0);
  pin_mode(GPIOB_BASE, 13, GPIO_MODE_AF, 5);
  pin_mode(GPIOB_BASE, 14, GPIO_MODE_AF, 5);
  pin_mode(GPIOB_BASE, 15, GPIO_MODE_AF, 5);
  pin_mode(GPIOC_BASE, 6, GPIO_MODE_OUTPUT, 0);
}

static void timebase_init(void) {
  DEMCR |= DEMCR_TRCENA;
  DWT_CYCCNT = 0;
  DWT_CTRL |= DWT_CTRL_CYCCNTENA;
  /* TICKINT makes the tick a wake-up event for wfi; PRIMASK (set in the reset handler)
   * keeps the exception from being taken, so no handler runs. */
  SYST_RVR = SYSTICK_RELOAD;
  SYST_CVR = 0;
  SYST_CSR = SYST_CSR_CLKSOURCE | SYST_CSR_TICKINT | SYST_CSR_ENABLE;
  time_us = 0;
  cycles_last = 0;
  cycles_rem = 0;
  last_tick_cycles = 0;
}

void foot_hal_init(void) {
  clock_init();
  pins_init();
  foot_stm32g4_spi_init();
  foot_stm32g4_crc_init();
  timebase_init();
}

uint64_t foot_hal_time_us(void) {
  uint32_t now = DWT_CYCCNT;
  cycles_rem += now - cycles_last;
  cycles_last = now;
  uint32_t whole = cycles_rem / CYCLES_PER_US;
  cycles_rem -= whole * CYCLES_PER_US;
  time_us += whole;
  return time_us;
}

uint32_t foot_hal_cycles(void) { return DWT_CYCCNT; }

uint32_t foot_hal_wait_tick(void) {
  while ((SYST_CSR & SYST_CSR_COUNTFLAG) == 0u) {
    __asm volatile("wfi" ::: "memory");
    SCB_ICSR = SCB_ICSR_PENDSTCLR;
  }
  /* After an overrun the tick was already due and no wfi ran: clear its pending state too,
   * or it would wake every SPI wait of the next pass at once (a busy loop). */
  SCB_ICSR = SCB_ICSR_PENDSTCLR;
  uint32_t now = DWT_CYCCNT;
  uint32_t ticks = (now - last_tick_cycles + CYCLES_PER_TICK / 2u) / CYCLES_PER_TICK;
  last_tick_cycles = now;
  (void)foot_hal_time_us(); /* keeps the time base inside one CYCCNT wrap while idle */
  return ticks == 0u ? 1u : ticks;
}

bool foot_hal_gpio_read(foot_pin pin) {
  switch (pin) {
    case FOOT_PIN_ADC_DRDY: return (GPIO_IDR(GPIOB_BASE) & (1u << 11)) != 0u;
    case FOOT_PIN_ADC_SYNC_RESET: return (GPIO_IDR(GPIOB_BASE) & (1u << 10)) != 0u;
    case FOOT_PIN_LED: return (GPIO_IDR(GPIOC_BASE) & (1u << 6)) != 0u;
    default: return false;
  }
}

void foot_hal_gpio_write(foot_pin pin, bool level_high) {
  uint32_t port, bit;
  switch (pin) {
    case FOOT_PIN_ADC_SYNC_RESET:
      port = GPIOB_BASE;
      bit = 10;
      break;
    case FOOT_PIN_LED:
      port = GPIOC_BASE;
      bit = 6;
      break;
    default: return; /* DRDY is an input */
  }
  GPIO_BSRR(port) = level_high ? (1u << bit) : (1u << (bit + 16u));
}

void foot_hal_watchdog_start(uint32_t timeout_ms) {
  if (timeout_ms < 1u) timeout_ms = 1u;
  if (timeout_ms > 4095u) timeout_ms = 4095u;
  IWDG_KR = IWDG_KR_START;
  IWDG_KR = IWDG_KR_UNLOCK;
  IWDG_PR = 3u; /* LSI 32 kHz / 32 = one count per ms */
  IWDG_RLR = timeout_ms;
  wait_set(&IWDG_SR, 0x7u, 0u);
  IWDG_KR = IWDG_KR_RELOAD;
}

void foot_hal_watchdog_kick(void) { IWDG_KR = IWDG_KR_RELOAD; }

void foot_hal_reboot(void) {
  __asm volatile("dsb" ::: "memory");
  SCB_AIRCR = SCB_AIRCR_VECTKEY | SCB_AIRCR_SYSRESETREQ;
  __asm volatile("dsb" ::: "memory");
  for (;;) {
    __asm volatile("wfi");
  }
}
