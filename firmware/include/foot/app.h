/* The foot application: everything the 1 kHz super-loop does, independent of the port. */
#ifndef FOOT_APP_H
#define FOOT_APP_H

#include <stdint.h>

typedef struct {
  uint64_t tick_count;
  uint32_t overruns; /* ticks lost because one loop pass took longer than 1 ms */
} foot_app;

void foot_app_init(foot_app *app);
/* One pass of the super-loop; elapsed_ticks as returned by foot_hal_wait_tick(). */
void foot_app_tick(foot_app *app, uint32_t elapsed_ticks);

#endif
