/* Hardware abstraction of the foot controller board (BOARD.md).
 * Drivers and application code see only this interface; the `stm32g4` port implements it
 * at register level, the `native` port implements it for host unit tests with scripted
 * devices. Every call that can fail returns a foot_hal_status. */
#ifndef FOOT_HAL_H
#define FOOT_HAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef enum {
  FOOT_HAL_OK = 0,
  FOOT_HAL_TIMEOUT = -1,  /* a peripheral flag did not come up in time */
  FOOT_HAL_BUSY = -2,     /* queue full, try again next tick */
  FOOT_HAL_BAD_ARG = -3,  /* address/length/alignment not allowed */
  FOOT_HAL_HW_ERROR = -4, /* the peripheral reported an error (flash SR, bus-off, ...) */
} foot_hal_status;

/* SPI devices: each maps to a bus (SPI1 for both IMUs, SPI2 for the ADC) and a chip select. */
typedef enum {
  FOOT_SPI_IMU_SOLE = 0,
  FOOT_SPI_IMU_SHANK = 1,
  FOOT_SPI_ADC = 2,
  FOOT_SPI_DEVICE_COUNT = 3,
} foot_spi_device;

/* MPU-9250 registers must be accessed at <= 1 MHz, sensor data may be read at <= 20 MHz. */
typedef enum {
  FOOT_SPI_SLOW = 0, /* fPCLK/256 = 664 kHz */
  FOOT_SPI_FAST = 1, /* fPCLK/16 = 10.6 MHz */
} foot_spi_speed;

typedef enum {
  FOOT_PIN_ADC_DRDY = 0,       /* input, active low */
  FOOT_PIN_ADC_SYNC_RESET = 1, /* output, active low */
  FOOT_PIN_LED = 2,            /* output */
  FOOT_PIN_COUNT = 3,
} foot_pin;

#define FOOT_CAN_MAX_LEN 64u

typedef struct {
  uint32_t id; /* 11-bit standard identifier */
  uint8_t len; /* payload bytes, one of the CAN FD lengths 0..8,12,16,20,24,32,48,64 */
  uint8_t data[FOOT_CAN_MAX_LEN];
} foot_can_frame;

typedef struct {
  uint32_t tx_dropped;  /* frames refused because the TX queue was full */
  uint32_t rx_overflow; /* RX FIFO0 message lost events seen */
  uint32_t bus_off;     /* bus-off events (recovered by leaving init mode) */
} foot_can_counters;

/* Board bring-up: clocks, pins, SPI buses, SysTick, cycle counter. */
void foot_hal_init(void);

/* Full-duplex transfer of len bytes with the device's chip select held low throughout.
 * rx may be NULL when the answer is not needed. */
foot_hal_status foot_hal_spi_transfer(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx, uint8_t *rx,
                                      size_t len);

/* Starts a transfer that keeps shifting while the CPU does other work (the stm32g4 port
 * moves it with DMA); foot_hal_spi_wait() completes it and returns its status (the
 * stm32g4 port sleeps until the last byte is in). One transfer per bus at a time
 * (FOOT_HAL_BUSY otherwise); buffers must stay valid until the wait. */
foot_hal_status foot_hal_spi_start(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx, uint8_t *rx,
                                   size_t len);
foot_hal_status foot_hal_spi_wait(foot_spi_device dev);
/* One non-blocking look at both buses for started transfers, called between pieces of
 * other work; a port whose transfers progress by themselves (DMA) has nothing to do. */
void foot_hal_spi_poll(void);

bool foot_hal_gpio_read(foot_pin pin);
void foot_hal_gpio_write(foot_pin pin, bool level_high);

/* Monotonic time since boot in microseconds (64-bit, never wraps in practice). */
uint64_t foot_hal_time_us(void);
/* Sleeps until the next 1 ms scheduler tick. Returns the number of ticks that elapsed
 * since the previous call (1 normally; more means the loop overran). */
uint32_t foot_hal_wait_tick(void);
/* Free-running core cycle counter (DWT CYCCNT on the MCU), wraps at 2^32. */
uint32_t foot_hal_cycles(void);
/* Cycles the core has slept inside HAL waits (wfi until a DMA transfer completes), wraps
 * at 2^32: the CPU load of a stretch of code is its foot_hal_cycles() delta minus this
 * one's. */
uint32_t foot_hal_sleep_cycles(void);

/* CRC-16/CCITT-FALSE continued from crc (the contract of sf_crc16_ccitt, which the native
 * port uses; the stm32g4 port runs it on the CRC calculation unit). */
uint16_t foot_hal_crc16_ccitt(uint16_t crc, const uint8_t *data, size_t len);

/* CAN FD with bit-rate switching. The acceptance filter passes only identifiers whose
 * node nibble (id & 0xF) is node_id or 0xF (broadcast). */
foot_hal_status foot_hal_can_init(uint8_t node_id);
foot_hal_status foot_hal_can_send(const foot_can_frame *frame);
bool foot_hal_can_receive(foot_can_frame *frame);
void foot_hal_can_counters(foot_can_counters *out);

/* Flash: erase whole 2 KiB pages, program in 8-byte aligned double words. */
#define FOOT_FLASH_PAGE_BYTES 2048u
foot_hal_status foot_hal_flash_erase_page(uint32_t addr);
/* Starts a page erase and returns at once; foot_hal_flash_poll() says FOOT_HAL_BUSY until
 * it is done, then its result (once). Erases are only ever in bank 2 and the application
 * runs from bank 1, so the core runs on meanwhile (read-while-write across banks); a read of
 * bank 2 (staging area, config pages) during the erase would stall the core, so nothing
 * reads it until the poll says done. Any other flash call waits for the erase first. */
foot_hal_status foot_hal_flash_erase_start(uint32_t addr);
foot_hal_status foot_hal_flash_poll(void);
foot_hal_status foot_hal_flash_program(uint32_t addr, const void *data, size_t len);
void foot_hal_flash_read(uint32_t addr, void *out, size_t len);

/* Independent watchdog: once started it cannot be stopped; kick at least every timeout. */
void foot_hal_watchdog_start(uint32_t timeout_ms);
void foot_hal_watchdog_kick(void);

/* System reset (SCB AIRCR.SYSRESETREQ). Does not return on the MCU. */
void foot_hal_reboot(void);

#endif
