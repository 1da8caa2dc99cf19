#include "foot/reset_count.h"

#define RESET_MAGIC 0x52535443u /* "CTSR" */

/* .noinit is NOLOAD and outside .bss in foot.ld: SRAM keeps its content across a reset
 * but is random after power-on, hence the magic word. */
#if defined(__arm__)
#define NOINIT __attribute__((section(".noinit")))
#else
#define NOINIT
#endif

static NOINIT struct {
  uint32_t magic;
  uint32_t count;
  uint32_t check; /* ~count: guards against a power-on pattern that matches the magic */
} retained;

uint32_t foot_reset_count_boot(void) {
  if (retained.magic == RESET_MAGIC && retained.check == ~retained.count) {
    retained.count++;
  } else {
    retained.magic = RESET_MAGIC;
    retained.count = 0;
  }
  retained.check = ~retained.count;
  return retained.count;
}
