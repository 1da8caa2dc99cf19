/* Minimal STM32G474 register definitions (RM0440) and Cortex-M4 system registers
 * (ARMv7-M ARM). Only what the stm32g4 port uses; firmware/README.md lists every register
 * and bit touched so the emulator can model exactly this subset. */
#ifndef FOOT_STM32G4_REGS_H
#define FOOT_STM32G4_REGS_H

#include <stdint.h>

#define REG32(addr) (*(volatile uint32_t *)(uintptr_t)(addr))
#define REG8(addr) (*(volatile uint8_t *)(uintptr_t)(addr))

/* ---- PWR (0x4000_7000), RM0440 6.4 ---- */
#define PWR_BASE 0x40007000u
#define PWR_SR2 REG32(PWR_BASE + 0x14u)
#define PWR_SR2_VOSF (1u << 10) /* regulator still moving to the requested level */
#define PWR_CR5 REG32(PWR_BASE + 0x80u)
#define PWR_CR5_R1MODE (1u << 8) /* 1 = range 1 normal (reset), 0 = range 1 boost */

/* ---- RCC (0x4002_1000) ---- */
#define RCC_BASE 0x40021000u
#define RCC_CR REG32(RCC_BASE + 0x00u)
#define RCC_CR_HSEON (1u << 16)
#define RCC_CR_HSERDY (1u << 17)
#define RCC_CR_PLLON (1u << 24)
#define RCC_CR_PLLRDY (1u << 25)
#define RCC_CFGR REG32(RCC_BASE + 0x08u)
#define RCC_CFGR_SW_MASK 0x3u
#define RCC_CFGR_SW_PLL 0x3u
#define RCC_CFGR_SWS_SHIFT 2u
#define RCC_CFGR_HPRE_SHIFT 4u /* AHB prescaler, 0 = /1, 8 = /2 */
#define RCC_CFGR_HPRE_MASK (0xFu << 4)
#define RCC_CFGR_HPRE_DIV2 (0x8u << 4)
#define RCC_PLLCFGR REG32(RCC_BASE + 0x0Cu)
#define RCC_PLLCFGR_PLLSRC_HSE 0x3u
#define RCC_PLLCFGR_PLLM_SHIFT 4u /* M = field + 1 */
#define RCC_PLLCFGR_PLLN_SHIFT 8u /* N = field */
#define RCC_PLLCFGR_PLLQEN (1u << 20)
#define RCC_PLLCFGR_PLLQ_SHIFT 21u /* 0 = /2 */
#define RCC_PLLCFGR_PLLREN (1u << 24)
#define RCC_PLLCFGR_PLLR_SHIFT 25u /* 0 = /2 */
#define RCC_AHB1ENR REG32(RCC_BASE + 0x48u)
#define RCC_AHB1ENR_DMA1EN (1u << 0)
#define RCC_AHB1ENR_DMAMUX1EN (1u << 2)
#define RCC_AHB2ENR REG32(RCC_BASE + 0x4Cu)
#define RCC_AHB2ENR_GPIOAEN (1u << 0)
#define RCC_AHB2ENR_GPIOBEN (1u << 1)
#define RCC_AHB2ENR_GPIOCEN (1u << 2)
#define RCC_APB1ENR1 REG32(RCC_BASE + 0x58u)
#define RCC_APB1ENR1_SPI2EN (1u << 14)
#define RCC_APB1ENR1_FDCANEN (1u << 25)
#define RCC_APB1ENR1_PWREN (1u << 28)
#define RCC_APB2ENR REG32(RCC_BASE + 0x60u)
#define RCC_APB2ENR_SPI1EN (1u << 12)
#define RCC_CCIPR REG32(RCC_BASE + 0x88u)
#define RCC_CCIPR_FDCANSEL_MASK (0x3u << 24)
#define RCC_CCIPR_FDCANSEL_PLLQ (0x1u << 24)

/* ---- FLASH interface (0x4002_2000) ---- */
#define FLASH_BASE_REG 0x40022000u
#define FLASH_ACR REG32(FLASH_BASE_REG + 0x00u)
#define FLASH_ACR_LATENCY_MASK 0xFu
#define FLASH_ACR_PRFTEN (1u << 8)
#define FLASH_ACR_ICEN (1u << 9)
#define FLASH_ACR_DCEN (1u << 10)
#define FLASH_KEYR REG32(FLASH_BASE_REG + 0x08u)
#define FLASH_KEY1 0x45670123u
#define FLASH_KEY2 0xCDEF89ABu
#define FLASH_SR REG32(FLASH_BASE_REG + 0x10u)
#define FLASH_SR_EOP (1u << 0)
#define FLASH_SR_ERRORS 0xC3FAu /* OPERR PROGERR WRPERR PGAERR SIZERR PGSERR MISERR FASTERR RDERR OPTVERR */
#define FLASH_SR_BSY (1u << 16)
#define FLASH_CR REG32(FLASH_BASE_REG + 0x14u)
#define FLASH_CR_PG (1u << 0)
#define FLASH_CR_PER (1u << 1)
#define FLASH_CR_PNB_SHIFT 3u /* 7-bit page number within the bank */
#define FLASH_CR_BKER (1u << 11)
#define FLASH_CR_STRT (1u << 16)
#define FLASH_CR_LOCK (1u << 31)

/* ---- GPIO (AHB2) ---- */
#define GPIOA_BASE 0x48000000u
#define GPIOB_BASE 0x48000400u
#define GPIOC_BASE 0x48000800u
#define GPIO_MODER(b) REG32((b) + 0x00u)
#define GPIO_OSPEEDR(b) REG32((b) + 0x08u)
#define GPIO_PUPDR(b) REG32((b) + 0x0Cu)
#define GPIO_IDR(b) REG32((b) + 0x10u)
#define GPIO_BSRR(b) REG32((b) + 0x18u)
#define GPIO_AFRL(b) REG32((b) + 0x20u)
#define GPIO_AFRH(b) REG32((b) + 0x24u)
#define GPIO_MODE_INPUT 0u
#define GPIO_MODE_OUTPUT 1u
#define GPIO_MODE_AF 2u

/* ---- SPI (SPI1 on APB2, SPI2 on APB1) ---- */
#define SPI1_BASE 0x40013000u
#define SPI2_BASE 0x40003800u
#define SPI_CR1(b) REG32((b) + 0x00u)
#define SPI_CR1_CPHA (1u << 0)
#define SPI_CR1_CPOL (1u << 1)
#define SPI_CR1_MSTR (1u << 2)
#define SPI_CR1_BR_SHIFT 3u /* fPCLK / 2^(BR+1) */
#define SPI_CR1_BR_MASK (0x7u << 3)
#define SPI_CR1_SPE (1u << 6)
#define SPI_CR1_SSI (1u << 8)
#define SPI_CR1_SSM (1u << 9)
#define SPI_CR2(b) REG32((b) + 0x04u)
#define SPI_CR2_DS_8BIT (0x7u << 8)
#define SPI_CR2_RXDMAEN (1u << 0)
#define SPI_CR2_TXDMAEN (1u << 1)
#define SPI_CR2_FRXTH (1u << 12)
#define SPI_SR(b) REG32((b) + 0x08u)
#define SPI_SR_RXNE (1u << 0)
#define SPI_SR_TXE (1u << 1)
#define SPI_SR_BSY (1u << 7)
#define SPI_SR_FRLVL_MASK (0x3u << 9)
#define SPI_SR_FTLVL_MASK (0x3u << 11)
/* 8-bit frames need byte accesses to DR: a 16-bit access would move two frames. */
#define SPI_DR8(b) REG8((b) + 0x0Cu)
#define SPI_BR_DIV16 3u
#define SPI_BR_DIV256 7u

/* ---- DMA1 (0x4002_0000, RM0440 12) and DMAMUX1 (0x4002_0800, RM0440 13) ---- */
#define DMA1_BASE 0x40020000u
#define DMA_ISR REG32(DMA1_BASE + 0x00u)
#define DMA_IFCR REG32(DMA1_BASE + 0x04u)
/* Channel ch = 1..8: flags GIF, TCIF, HTIF, TEIF at bits 4 (ch - 1) + 0..3. */
#define DMA_FLAG_GIF(ch) (1u << (4u * ((ch)-1u)))
#define DMA_FLAG_TCIF(ch) (2u << (4u * ((ch)-1u)))
#define DMA_FLAG_TEIF(ch) (8u << (4u * ((ch)-1u)))
#define DMA_CCR(ch) REG32(DMA1_BASE + 0x08u + 0x14u * ((ch)-1u))
#define DMA_CNDTR(ch) REG32(DMA1_BASE + 0x0Cu + 0x14u * ((ch)-1u))
#define DMA_CPAR(ch) REG32(DMA1_BASE + 0x10u + 0x14u * ((ch)-1u))
#define DMA_CMAR(ch) REG32(DMA1_BASE + 0x14u + 0x14u * ((ch)-1u))
#define DMA_CCR_EN (1u << 0)
#define DMA_CCR_TCIE (1u << 1)
#define DMA_CCR_TEIE (1u << 3)
#define DMA_CCR_DIR_FROM_MEMORY (1u << 4)
#define DMA_CCR_MINC (1u << 7)
#define DMA_CCR_PL_HIGH (2u << 12)                   /* PSIZE = MSIZE = 0: 8-bit items */
#define DMAMUX1_CCR(x) REG32(0x40020800u + 4u * (x)) /* DMAMUX channel x drives DMA1 channel x + 1 */
#define DMAMUX_REQ_SPI1_RX 10u
#define DMAMUX_REQ_SPI1_TX 11u
#define DMAMUX_REQ_SPI2_RX 12u
#define DMAMUX_REQ_SPI2_TX 13u
#define IRQ_DMA1_CH(ch) (10u + (ch)) /* DMA1_Channel1..7 = IRQ 11..17 */

/* ---- CRC calculation unit (0x4002_3000, RM0440 15) ---- */
#define CRC_BASE 0x40023000u
#define CRC_DR32 REG32(CRC_BASE + 0x00u)
#define CRC_DR8 REG8(CRC_BASE + 0x00u) /* the access width is the data width */
#define CRC_CR REG32(CRC_BASE + 0x08u)
#define CRC_CR_RESET (1u << 0)
#define CRC_CR_POLYSIZE_16 (1u << 3)
#define CRC_INIT REG32(CRC_BASE + 0x10u)
#define CRC_POL REG32(CRC_BASE + 0x14u)
#define RCC_AHB1ENR_CRCEN (1u << 12)

/* ---- FDCAN1 (0x4000_6400) and its message RAM (0x4000_A400) ---- */
#define FDCAN1_BASE 0x40006400u
#define FDCAN_DBTP REG32(FDCAN1_BASE + 0x0Cu)
#define FDCAN_DBTP_TDC (1u << 23)
#define FDCAN_CCCR REG32(FDCAN1_BASE + 0x18u)
#define FDCAN_CCCR_INIT (1u << 0)
#define FDCAN_CCCR_CCE (1u << 1)
#define FDCAN_CCCR_FDOE (1u << 8)
#define FDCAN_CCCR_BRSE (1u << 9)
#define FDCAN_NBTP REG32(FDCAN1_BASE + 0x1Cu)
#define FDCAN_PSR REG32(FDCAN1_BASE + 0x44u)
#define FDCAN_PSR_BO (1u << 7)
#define FDCAN_TDCR REG32(FDCAN1_BASE + 0x48u)
#define FDCAN_IR REG32(FDCAN1_BASE + 0x50u)
#define FDCAN_IR_RF0L (1u << 2)
#define FDCAN_RXGFC REG32(FDCAN1_BASE + 0x80u)
#define FDCAN_RXGFC_LSS_SHIFT 16u
#define FDCAN_RXGFC_ANFS_REJECT (0x2u << 4)
#define FDCAN_RXGFC_ANFE_REJECT (0x2u << 2)
#define FDCAN_RXGFC_RRFS (1u << 1)
#define FDCAN_RXGFC_RRFE (1u << 0)
#define FDCAN_RXF0S REG32(FDCAN1_BASE + 0x90u)
#define FDCAN_RXF0S_F0FL_MASK 0xFu
#define FDCAN_RXF0S_F0GI_SHIFT 8u
#define FDCAN_RXF0S_F0GI_MASK (0x3u << 8)
#define FDCAN_RXF0A REG32(FDCAN1_BASE + 0x94u)
#define FDCAN_TXBC REG32(FDCAN1_BASE + 0xC0u)
#define FDCAN_TXBC_TFQM (1u << 24)
#define FDCAN_TXFQS REG32(FDCAN1_BASE + 0xC4u)
#define FDCAN_TXFQS_TFQPI_SHIFT 16u
#define FDCAN_TXFQS_TFQPI_MASK (0x3u << 16)
#define FDCAN_TXFQS_TFQF (1u << 21)
#define FDCAN_TXBAR REG32(FDCAN1_BASE + 0xCCu)

#define FDCAN1_RAM 0x4000A400u
#define FDCAN_RAM_STD_FILTER (FDCAN1_RAM + 0x000u) /* 28 x 1 word */
#define FDCAN_RAM_RXFIFO0 (FDCAN1_RAM + 0x0B0u)    /* 3 x 18 words */
#define FDCAN_RAM_TXBUF (FDCAN1_RAM + 0x278u)      /* 3 x 18 words */
#define FDCAN_RAM_ELEMENT_BYTES 72u
#define FDCAN_RAM_BYTES 0x350u

/* ---- IWDG (0x4000_3000), clocked by LSI 32 kHz ---- */
#define IWDG_BASE 0x40003000u
#define IWDG_KR REG32(IWDG_BASE + 0x00u)
#define IWDG_KR_START 0xCCCCu
#define IWDG_KR_RELOAD 0xAAAAu
#define IWDG_KR_UNLOCK 0x5555u
#define IWDG_PR REG32(IWDG_BASE + 0x04u)
#define IWDG_RLR REG32(IWDG_BASE + 0x08u)
#define IWDG_SR REG32(IWDG_BASE + 0x0Cu)

/* ---- Cortex-M4 system control space (0xE000_E000 page) ---- */
#define SYST_CSR REG32(0xE000E010u)
#define SYST_CSR_ENABLE (1u << 0)
#define SYST_CSR_TICKINT (1u << 1)
#define SYST_CSR_CLKSOURCE (1u << 2)
#define SYST_CSR_COUNTFLAG (1u << 16)
#define SYST_RVR REG32(0xE000E014u)
#define SYST_CVR REG32(0xE000E018u)
#define NVIC_ISER0 REG32(0xE000E100u)
#define NVIC_ICER0 REG32(0xE000E180u)
#define NVIC_ICPR0 REG32(0xE000E280u)
#define SCB_ICSR REG32(0xE000ED04u)
#define SCB_ICSR_PENDSTCLR (1u << 25)
#define SCB_AIRCR REG32(0xE000ED0Cu)
#define SCB_AIRCR_VECTKEY (0x05FAu << 16)
#define SCB_AIRCR_SYSRESETREQ (1u << 2)
#define SCB_CPACR REG32(0xE000ED88u)
#define SCB_CPACR_CP10_CP11_FULL (0xFu << 20)
#define DEMCR REG32(0xE000EDFCu)
#define DEMCR_TRCENA (1u << 24)
#define DWT_CTRL REG32(0xE0001000u)
#define DWT_CTRL_CYCCNTENA (1u << 0)
#define DWT_CYCCNT REG32(0xE0001004u)

#define FOOT_SYSCLK_HZ 170000000u

#endif
