/* Test-side controls of the `native` HAL port: scripted SPI devices, input pins, virtual
 * time, a CAN bus with the same acceptance filter as FDCAN1, a flash array with real
 * erase/program rules, watchdog and reboot observation. One board per process. */
#ifndef FOOT_NATIVE_H
#define FOOT_NATIVE_H

#include "foot/hal.h"

/* A device on a chip select: called per CS edge and per byte (full duplex). */
typedef struct {
  void (*select)(void *ctx, bool selected);
  uint8_t (*exchange)(void *ctx, uint8_t mosi, foot_spi_speed speed);
  void *ctx;
} foot_native_spi_model;

/* Called once per simulated 1 ms tick by foot_hal_wait_tick(), after time advanced. */
typedef void (*foot_native_tick_hook)(void *ctx, uint64_t time_us);

#define FOOT_NATIVE_FLASH_BASE 0x08000000u
#define FOOT_NATIVE_FLASH_BYTES (512u * 1024u)
#define FOOT_NATIVE_CAN_QUEUE 64u

/* Restores power-on state: no devices, time 0, empty queues, erased flash. */
void foot_native_reset(void);

void foot_native_attach_spi(foot_spi_device dev, const foot_native_spi_model *model);
/* Makes every transfer on dev fail with FOOT_HAL_TIMEOUT (a dead bus). */
void foot_native_spi_fail(foot_spi_device dev, bool fail);

void foot_native_set_pin(foot_pin pin, bool level_high);
bool foot_native_pin(foot_pin pin);

void foot_native_set_tick_hook(foot_native_tick_hook hook, void *ctx);
void foot_native_advance_us(uint64_t dt_us);
/* Cycles the cycle counter advances per foot_hal_cycles() call (default 100). */
void foot_native_set_cycles_per_read(uint32_t cycles);

/* Puts a frame on the bus towards the MCU; false if the acceptance filter rejects it. */
bool foot_native_can_push_rx(const foot_can_frame *frame);
bool foot_native_can_pop_tx(foot_can_frame *frame);
size_t foot_native_can_tx_pending(void);
int foot_native_can_node(void); /* node the filter was set up for, -1 before init */

uint8_t *foot_native_flash(uint32_t addr);
/* Makes the next erase or program fail with FOOT_HAL_HW_ERROR. */
void foot_native_flash_fail_next(void);
/* A background erase (foot_hal_flash_erase_start) takes the silicon's page erase time of
 * virtual time; busy while it runs. */
#define FOOT_NATIVE_ERASE_US 22000u
bool foot_native_flash_busy(void);
uint32_t foot_native_flash_erases(void); /* pages erased since reset, both ways */
/* Lowest writable address (default 0x0804_0000, bank 2, as the application's port; the
 * bootloader's tests open the application slot too). */
void foot_native_flash_writable_from(uint32_t addr);
/* Power cut at the nth flash operation from now (page erase or double-word program; 0: none):
 * that page or double word is left undefined (bytes from seed), every later erase or program
 * fails and changes nothing until foot_native_flash_restore() (power back on). */
void foot_native_flash_cut_at(uint64_t nth_op, uint32_t seed);
void foot_native_flash_restore(void);
bool foot_native_flash_cut(void);     /* the cut happened, power not restored */
uint64_t foot_native_flash_ops(void); /* operations counted since foot_native_flash_cut_at */

uint32_t foot_native_watchdog_kicks(void);
uint32_t foot_native_watchdog_timeout_ms(void);
uint32_t foot_native_reboots(void);

#endif
