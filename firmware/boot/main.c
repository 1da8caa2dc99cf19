/* Bootloader entry (firmware/boot/README.md): finish or roll back an install, check the
 * slot's image descriptor, jump into the application (VTOR, MSP, reset handler) only if it
 * verifies; otherwise stay here and answer on the bus (service.c), so the foot can be updated
 * again. A flash error in the boot's own work (a swap step that failed): no service (the
 * staging slot holds half a swap); the watchdog reboots and the work is tried again. */
#include <stdint.h>

#include "boot_flow.h"
#include "foot/crc32.h"
#include "foot/hal.h"
#include "regs.h"
#include "service.h"

extern uint32_t _sidata, _sdata, _edata; /* boot.ld: .data's initial values end the image */

#define SCB_VTOR REG32(0xE000ED08u)
/* Generous: a swap step erases one page and programs it (~25 ms on silicon). */
#define BOOT_WATCHDOG_MS 1000u

static void kick(void) { foot_hal_watchdog_kick(); }

static void __attribute__((noreturn)) jump(uint32_t initial_sp, uint32_t entry) {
  SCB_VTOR = FOOT_APP_ADDR;
  __asm volatile("dsb\n\tisb" ::: "memory");
  __asm volatile("msr msp, %0\n\tbx %1" : : "r"(initial_sp), "r"(entry) : "memory");
  for (;;) {
  }
}

/* The bootloader's build ID (Heartbeat BuildId): the CRC-32 of its flash image, boot.bin. */
static uint32_t own_build_id(void) {
  const uint8_t *start = (const uint8_t *)0x08000000u;
  const uint8_t *end = (const uint8_t *)&_sidata + ((uint8_t *)&_edata - (uint8_t *)&_sdata);
  return foot_crc32_final(foot_crc32_update(FOOT_CRC32_INIT, start, (size_t)(end - start)));
}

static foot_boot_service service;

int main(void) {
  foot_hal_watchdog_start(BOOT_WATCHDOG_MS);
  foot_boot_result r;
  foot_boot_run(&r, kick);
  if (r.jump) jump(r.initial_sp, r.entry);
  if (r.flash == FOOT_HAL_OK) {
    foot_hal_init(); /* clocks, pins, SysTick: the jump never takes this path */
    if (foot_boot_service_init(&service, own_build_id()) == FOOT_HAL_OK) {
      for (;;) foot_boot_service_tick(&service, foot_hal_wait_tick());
    }
  }
  for (;;) {
    __asm volatile("wfi"); /* the watchdog reboots, the boot's work runs again */
  }
}
