/* Reset entry and vector table for the STM32G474 (Cortex-M4F). The firmware never enables
 * an interrupt (polled super-loop), so every exception slot points at a handler that waits
 * for the watchdog to reset the board. */
#include <stdint.h>
#include <string.h>

#include "regs.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);

void foot_reset_handler(void);
void foot_fault_handler(void);

void foot_fault_handler(void) {
  for (;;) {
    __asm volatile("wfi");
  }
}

void foot_reset_handler(void) {
  /* PRIMASK set: SysTick may become pending (it is the wfi wake-up source) but no
   * exception handler is ever entered. */
  __asm volatile("cpsid i" ::: "memory");
  /* The FPU must be enabled before the first floating-point instruction. */
  SCB_CPACR |= SCB_CPACR_CP10_CP11_FULL;
  __asm volatile("dsb\n\tisb" ::: "memory");
  uint32_t *src = &_sidata;
  for (uint32_t *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (uint32_t *dst = &_sbss; dst < &_ebss;) *dst++ = 0u;
  (void)main();
  foot_fault_handler();
}

typedef void (*vector_fn)(void);

/* Cortex-M core vectors: initial SP, reset, NMI, HardFault, MemManage, BusFault,
 * UsageFault, 4 reserved, SVCall, DebugMon, reserved, PendSV, SysTick. */
__attribute__((section(".isr_vector"), used)) const vector_fn foot_vectors[16] = {
    (vector_fn)(uintptr_t)&_estack,
    foot_reset_handler,
    foot_fault_handler,
    foot_fault_handler,
    foot_fault_handler,
    foot_fault_handler,
    foot_fault_handler,
    0,
    0,
    0,
    0,
    foot_fault_handler,
    foot_fault_handler,
    0,
    foot_fault_handler,
    foot_fault_handler,
};
