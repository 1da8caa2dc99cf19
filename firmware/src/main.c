/* MCU entry: bring up the board, then run the 1 kHz super-loop forever. */
#include "foot/app.h"
#include "foot/hal.h"

static foot_app app;

int main(void) {
  foot_hal_init();
  foot_app_init(&app);
  for (;;) {
    uint32_t elapsed = foot_hal_wait_tick();
    foot_app_tick(&app, elapsed);
  }
}
