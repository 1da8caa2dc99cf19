/* Counts resets since power-on in a RAM word the startup code does not clear, so the
 * heartbeat can report watchdog and commanded reboots without reading reset flags. */
#ifndef FOOT_RESET_COUNT_H
#define FOOT_RESET_COUNT_H

#include <stdint.h>

/* Call once at boot: returns resets since power-on (0 after power-on). */
uint32_t foot_reset_count_boot(void);

#endif
