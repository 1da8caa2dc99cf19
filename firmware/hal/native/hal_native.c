/* `native` HAL port: the board simulated in plain C for host unit tests. */
#include <string.h>

#include "foot_native.h"
#include "sf/e2e.h" /* sf_crc16_ccitt: the software CRC stands in for the CRC unit */
#include "sf/protocol.h"

typedef struct {
  foot_native_spi_model model;
  bool attached;
  bool fail;
} spi_slot;

static struct {
  spi_slot spi[FOOT_SPI_DEVICE_COUNT];
  bool spi_pending[FOOT_SPI_DEVICE_COUNT];
  foot_hal_status spi_result[FOOT_SPI_DEVICE_COUNT];
  bool pins[FOOT_PIN_COUNT];
  uint64_t time_us;
  uint32_t cycles;
  uint32_t cycles_per_read;
  foot_native_tick_hook hook;
  void *hook_ctx;
  foot_can_frame rx[FOOT_NATIVE_CAN_QUEUE], tx[FOOT_NATIVE_CAN_QUEUE];
  size_t rx_head, rx_count, tx_head, tx_count;
  int node;
  foot_can_counters can;
  uint8_t flash[FOOT_NATIVE_FLASH_BYTES];
  bool flash_fail_next;
  uint64_t flash_busy_until_us; /* a background erase runs until then */
  foot_hal_status flash_result; /* of that erase, for the poll */
  uint32_t flash_erases;
  uint32_t wd_kicks, wd_timeout_ms, reboots;
} board;

static void flash_controls_reset(void);

void foot_native_reset(void) {
  flash_controls_reset();
  memset(&board, 0, sizeof board);
  memset(board.flash, 0xFF, sizeof board.flash);
  board.cycles_per_read = 100;
  board.node = -1;
  board.pins[FOOT_PIN_ADC_DRDY] = true;
  board.pins[FOOT_PIN_ADC_SYNC_RESET] = true;
}

void foot_native_attach_spi(foot_spi_device dev, const foot_native_spi_model *model) {
  board.spi[dev].model = *model;
  board.spi[dev].attached = true;
}

void foot_native_spi_fail(foot_spi_device dev, bool fail) { board.spi[dev].fail = fail; }
void foot_native_set_pin(foot_pin pin, bool level_high) { board.pins[pin] = level_high; }
bool foot_native_pin(foot_pin pin) { return board.pins[pin]; }

void foot_native_set_tick_hook(foot_native_tick_hook hook, void *ctx) {
  board.hook = hook;
  board.hook_ctx = ctx;
}

void foot_native_advance_us(uint64_t dt_us) { board.time_us += dt_us; }
void foot_native_set_cycles_per_read(uint32_t cycles) { board.cycles_per_read = cycles; }

void foot_hal_init(void) {}

foot_hal_status foot_hal_spi_transfer(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx, uint8_t *rx,
                                      size_t len) {
  if (dev >= FOOT_SPI_DEVICE_COUNT) return FOOT_HAL_BAD_ARG;
  spi_slot *s = &board.spi[dev];
  if (s->fail) return FOOT_HAL_TIMEOUT;
  if (s->attached && s->model.select) s->model.select(s->model.ctx, true);
  for (size_t i = 0; i < len; ++i) {
    uint8_t mosi = tx ? tx[i] : 0u;
    /* An absent device leaves MISO floating high: reads return 0xFF. */
    uint8_t miso = s->attached ? s->model.exchange(s->model.ctx, mosi, speed) : 0xFFu;
    if (rx) rx[i] = miso;
  }
  if (s->attached && s->model.select) s->model.select(s->model.ctx, false);
  return FOOT_HAL_OK;
}

/* Models answer instantly: a started transfer is complete at once; its status is kept. */
foot_hal_status foot_hal_spi_start(foot_spi_device dev, foot_spi_speed speed, const uint8_t *tx, uint8_t *rx,
                                   size_t len) {
  if (dev >= FOOT_SPI_DEVICE_COUNT) return FOOT_HAL_BAD_ARG;
  if (board.spi_pending[dev]) return FOOT_HAL_BUSY;
  board.spi_pending[dev] = true;
  board.spi_result[dev] = foot_hal_spi_transfer(dev, speed, tx, rx, len);
  return FOOT_HAL_OK;
}

/* Transfers complete at start here: nothing to service. */
void foot_hal_spi_poll(void) {}

foot_hal_status foot_hal_spi_wait(foot_spi_device dev) {
  if (dev >= FOOT_SPI_DEVICE_COUNT) return FOOT_HAL_BAD_ARG;
  if (!board.spi_pending[dev]) return FOOT_HAL_OK;
  board.spi_pending[dev] = false;
  return board.spi_result[dev];
}

bool foot_hal_gpio_read(foot_pin pin) { return pin < FOOT_PIN_COUNT && board.pins[pin]; }

void foot_hal_gpio_write(foot_pin pin, bool level_high) {
  if (pin != FOOT_PIN_ADC_DRDY && pin < FOOT_PIN_COUNT) board.pins[pin] = level_high;
}

uint64_t foot_hal_time_us(void) { return board.time_us; }

uint32_t foot_hal_wait_tick(void) {
  board.time_us = (board.time_us / 1000u + 1u) * 1000u;
  if (board.hook) board.hook(board.hook_ctx, board.time_us);
  return 1;
}

uint32_t foot_hal_cycles(void) {
  board.cycles += board.cycles_per_read;
  return board.cycles;
}

uint16_t foot_hal_crc16_ccitt(uint16_t crc, const uint8_t *data, size_t len) { return sf_crc16_ccitt(crc, data, len); }

/* SPI here completes at start, so no wait ever sleeps. */
uint32_t foot_hal_sleep_cycles(void) { return 0u; }

static bool filter_accepts(uint32_t id) {
  uint32_t node = SF_ID_NODE(id);
  return board.node >= 0 && id <= 0x7FFu && (node == (uint32_t)board.node || node == SF_NODE_ALL);
}

foot_hal_status foot_hal_can_init(uint8_t node_id) {
  board.node = node_id;
  board.rx_count = board.tx_count = 0;
  return FOOT_HAL_OK;
}

foot_hal_status foot_hal_can_send(const foot_can_frame *frame) {
  if (frame->len > FOOT_CAN_MAX_LEN || frame->id > 0x7FFu) return FOOT_HAL_BAD_ARG;
  if (board.tx_count == FOOT_NATIVE_CAN_QUEUE) {
    board.can.tx_dropped++;
    return FOOT_HAL_BUSY;
  }
  board.tx[(board.tx_head + board.tx_count++) % FOOT_NATIVE_CAN_QUEUE] = *frame;
  return FOOT_HAL_OK;
}

bool foot_hal_can_receive(foot_can_frame *frame) {
  if (board.rx_count == 0) return false;
  *frame = board.rx[board.rx_head];
  board.rx_head = (board.rx_head + 1u) % FOOT_NATIVE_CAN_QUEUE;
  board.rx_count--;
  return true;
}

void foot_hal_can_counters(foot_can_counters *out) { *out = board.can; }

bool foot_native_can_push_rx(const foot_can_frame *frame) {
  if (!filter_accepts(frame->id)) return false;
  if (board.rx_count == FOOT_NATIVE_CAN_QUEUE) {
    board.can.rx_overflow++;
    return false;
  }
  board.rx[(board.rx_head + board.rx_count++) % FOOT_NATIVE_CAN_QUEUE] = *frame;
  return true;
}

bool foot_native_can_pop_tx(foot_can_frame *frame) {
  if (board.tx_count == 0) return false;
  *frame = board.tx[board.tx_head];
  board.tx_head = (board.tx_head + 1u) % FOOT_NATIVE_CAN_QUEUE;
  board.tx_count--;
  return true;
}

size_t foot_native_can_tx_pending(void) { return board.tx_count; }
int foot_native_can_node(void) { return board.node; }

uint8_t *foot_native_flash(uint32_t addr) { return &board.flash[addr - FOOT_NATIVE_FLASH_BASE]; }
void foot_native_flash_fail_next(void) { board.flash_fail_next = true; }

/* Same rule as the stm32g4 port: the application writes bank 2 only (staging area, journal,
 * config pages); the bootloader also the application slot. */
static uint32_t flash_writable_from = 0x08040000u;
void foot_native_flash_writable_from(uint32_t addr) { flash_writable_from = addr; }

static bool flash_range_ok(uint32_t addr, size_t len) {
  return addr >= flash_writable_from && addr + len <= FOOT_NATIVE_FLASH_BASE + FOOT_NATIVE_FLASH_BYTES;
}

/* Power cut at the Nth flash operation (page erase or double-word program, counted from
 * foot_native_flash_cut_at): that page or double word is left undefined (seeded bytes),
 * and the flash is dead (every later operation fails, nothing changes) until restored. */
static struct {
  uint64_t ops, cut_at; /* cut_at 0: no cut armed */
  uint32_t prng;
  bool dead;
} cut;

void foot_native_flash_cut_at(uint64_t nth_op, uint32_t seed) {
  cut.ops = 0;
  cut.cut_at = nth_op;
  cut.prng = seed * 2654435761u + 1u;
  cut.dead = false;
}
void foot_native_flash_restore(void) {
  cut.cut_at = 0;
  cut.dead = false;
}
bool foot_native_flash_cut(void) { return cut.dead; }
static void flash_controls_reset(void) {
  foot_native_flash_restore();
  flash_writable_from = 0x08040000u;
}
uint64_t foot_native_flash_ops(void) { return cut.ops; }

static void scramble(uint8_t *p, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    cut.prng ^= cut.prng << 13;
    cut.prng ^= cut.prng >> 17;
    cut.prng ^= cut.prng << 5;
    p[i] = (uint8_t)cut.prng;
  }
}

/* Counts one operation on n bytes at p; false: the power is (now) off and p is left as the
 * cut left it. */
static bool flash_op(uint8_t *p, size_t n) {
  if (cut.dead) return false;
  cut.ops++;
  if (cut.cut_at != 0u && cut.ops == cut.cut_at) {
    cut.dead = true;
    scramble(p, n);
    return false;
  }
  return true;
}

static bool consume_failure(void) {
  bool f = board.flash_fail_next || cut.dead;
  board.flash_fail_next = false;
  return f;
}

foot_hal_status foot_hal_flash_erase_page(uint32_t addr) {
  if (!flash_range_ok(addr, FOOT_FLASH_PAGE_BYTES) || addr % FOOT_FLASH_PAGE_BYTES != 0u) {
    return FOOT_HAL_BAD_ARG;
  }
  board.flash_busy_until_us = 0; /* a blocking call waits for a background erase first */
  if (consume_failure() || !flash_op(foot_native_flash(addr), FOOT_FLASH_PAGE_BYTES)) {
    return FOOT_HAL_HW_ERROR;
  }
  memset(foot_native_flash(addr), 0xFF, FOOT_FLASH_PAGE_BYTES);
  board.flash_erases++;
  return FOOT_HAL_OK;
}

foot_hal_status foot_hal_flash_erase_start(uint32_t addr) {
  if (!flash_range_ok(addr, FOOT_FLASH_PAGE_BYTES) || addr % FOOT_FLASH_PAGE_BYTES != 0u) {
    return FOOT_HAL_BAD_ARG;
  }
  board.flash_busy_until_us = board.time_us + FOOT_NATIVE_ERASE_US;
  board.flash_result =
      consume_failure() || !flash_op(foot_native_flash(addr), FOOT_FLASH_PAGE_BYTES) ? FOOT_HAL_HW_ERROR : FOOT_HAL_OK;
  if (board.flash_result == FOOT_HAL_OK) memset(foot_native_flash(addr), 0xFF, FOOT_FLASH_PAGE_BYTES);
  board.flash_erases++;
  return FOOT_HAL_OK;
}

foot_hal_status foot_hal_flash_poll(void) {
  if (board.time_us < board.flash_busy_until_us) return FOOT_HAL_BUSY;
  board.flash_busy_until_us = 0;
  foot_hal_status st = board.flash_result;
  board.flash_result = FOOT_HAL_OK;
  return st;
}

bool foot_native_flash_busy(void) { return board.time_us < board.flash_busy_until_us; }
uint32_t foot_native_flash_erases(void) { return board.flash_erases; }

foot_hal_status foot_hal_flash_program(uint32_t addr, const void *data, size_t len) {
  if (!flash_range_ok(addr, len) || addr % 8u != 0u) return FOOT_HAL_BAD_ARG;
  board.flash_busy_until_us = 0; /* waits for a background erase first */
  if (consume_failure()) return FOOT_HAL_HW_ERROR;
  size_t padded = (len + 7u) & ~(size_t)7u;
  uint8_t *dst = foot_native_flash(addr);
  /* Silicon refuses (PROGERR) to program a double word that is not erased. */
  for (size_t i = 0; i < padded; ++i) {
    if (dst[i] != 0xFFu) return FOOT_HAL_HW_ERROR;
  }
  for (size_t off = 0; off < padded; off += 8u) {
    if (!flash_op(dst + off, 8u)) return FOOT_HAL_HW_ERROR;
    size_t n = len - off < 8u ? len - off : 8u;
    memcpy(dst + off, (const uint8_t *)data + off, n);
  }
  return FOOT_HAL_OK;
}

void foot_hal_flash_read(uint32_t addr, void *out, size_t len) { memcpy(out, foot_native_flash(addr), len); }

void foot_hal_watchdog_start(uint32_t timeout_ms) { board.wd_timeout_ms = timeout_ms; }
void foot_hal_watchdog_kick(void) { board.wd_kicks++; }
uint32_t foot_native_watchdog_kicks(void) { return board.wd_kicks; }
uint32_t foot_native_watchdog_timeout_ms(void) { return board.wd_timeout_ms; }
void foot_hal_reboot(void) { board.reboots++; }
uint32_t foot_native_reboots(void) { return board.reboots; }
