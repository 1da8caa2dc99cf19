/* stm32g4 port: flash erase/program in bank 2 only (update staging area, journal and config
 * pages). The application runs from bank 1, so bank-2 operations never stall instruction
 * fetch (read-while-write across banks) and a bad write can never brick the running image.
 * The bootloader (firmware/boot) builds this file with FOOT_FLASH_WRITABLE_START set to the
 * application slot: it installs images there, and never writes its own pages. */
#include <string.h>

#include "foot/hal.h"
#include "regs.h"

#define FLASH_BANK2_START 0x08040000u
#define FLASH_BASE_ADDR 0x08000000u
#define FLASH_END 0x08080000u
#ifndef FOOT_FLASH_WRITABLE_START
#define FOOT_FLASH_WRITABLE_START FLASH_BANK2_START
#endif
/* A page erase takes ~22 ms, a double-word program ~85 us (datasheet maxima ~40 ms). */
#define FLASH_POLLS 20000000u

static foot_hal_status wait_idle(void) {
  for (uint32_t i = 0; i < FLASH_POLLS; ++i) {
    if ((FLASH_SR & FLASH_SR_BSY) == 0u) {
      return (FLASH_SR & FLASH_SR_ERRORS) != 0u ? FOOT_HAL_HW_ERROR : FOOT_HAL_OK;
    }
  }
  return FOOT_HAL_TIMEOUT;
}

static foot_hal_status unlock(void) {
  if ((FLASH_CR & FLASH_CR_LOCK) != 0u) {
    FLASH_KEYR = FLASH_KEY1;
    FLASH_KEYR = FLASH_KEY2;
  }
  if ((FLASH_CR & FLASH_CR_LOCK) != 0u) return FOOT_HAL_HW_ERROR;
  FLASH_SR = FLASH_SR_ERRORS | FLASH_SR_EOP; /* write-1-to-clear leftovers */
  return FOOT_HAL_OK;
}

static void lock(void) { FLASH_CR = FLASH_CR_LOCK; }

foot_hal_status foot_hal_flash_erase_start(uint32_t addr) {
  if (addr < FOOT_FLASH_WRITABLE_START || addr >= FLASH_END || (addr % FOOT_FLASH_PAGE_BYTES) != 0u) {
    return FOOT_HAL_BAD_ARG;
  }
  foot_hal_status st = wait_idle();
  if (st == FOOT_HAL_OK) st = unlock();
  if (st != FOOT_HAL_OK) return st;
  uint32_t bank2 = addr >= FLASH_BANK2_START ? FLASH_CR_BKER : 0u;
  uint32_t page = ((addr - FLASH_BASE_ADDR) % (FLASH_BANK2_START - FLASH_BASE_ADDR)) / FOOT_FLASH_PAGE_BYTES;
  FLASH_CR = FLASH_CR_PER | bank2 | (page << FLASH_CR_PNB_SHIFT);
  FLASH_CR |= FLASH_CR_STRT;
  return FOOT_HAL_OK; /* CR stays unlocked until the poll sees the end */
}

foot_hal_status foot_hal_flash_poll(void) {
  uint32_t sr = FLASH_SR;
  if ((sr & FLASH_SR_BSY) != 0u) return FOOT_HAL_BUSY;
  lock();
  return (sr & FLASH_SR_ERRORS) != 0u ? FOOT_HAL_HW_ERROR : FOOT_HAL_OK;
}

foot_hal_status foot_hal_flash_erase_page(uint32_t addr) {
  foot_hal_status st = foot_hal_flash_erase_start(addr);
  if (st != FOOT_HAL_OK) return st;
  st = wait_idle();
  lock();
  return st;
}

foot_hal_status foot_hal_flash_program(uint32_t addr, const void *data, size_t len) {
  if (addr < FOOT_FLASH_WRITABLE_START || addr + len > FLASH_END || (addr % 8u) != 0u) {
    return FOOT_HAL_BAD_ARG;
  }
  foot_hal_status st = wait_idle();
  if (st == FOOT_HAL_OK) st = unlock();
  if (st != FOOT_HAL_OK) return st;
  FLASH_CR = FLASH_CR_PG;
  const uint8_t *src = data;
  for (size_t off = 0; off < len && st == FOOT_HAL_OK; off += 8u) {
    uint8_t dw[8];
    memset(dw, 0xFF, sizeof dw); /* a partial last double word keeps erased bytes */
    memcpy(dw, src + off, len - off < 8u ? len - off : 8u);
    uint32_t lo, hi;
    memcpy(&lo, dw, 4);
    memcpy(&hi, dw + 4, 4);
    REG32(addr + off) = lo;
    REG32(addr + off + 4u) = hi;
    st = wait_idle();
    FLASH_SR = FLASH_SR_EOP;
  }
  lock();
  return st;
}

void foot_hal_flash_read(uint32_t addr, void *out, size_t len) { memcpy(out, (const void *)(uintptr_t)addr, len); }
