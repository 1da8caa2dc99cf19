#include "foot/app.h"

#include "foot/hal.h"

#define WATCHDOG_MS 50u

void foot_app_init(foot_app *app) {
  app->tick_count = 0;
  app->overruns = 0;
  foot_hal_watchdog_start(WATCHDOG_MS);
}

void foot_app_tick(foot_app *app, uint32_t elapsed_ticks) {
  app->tick_count++;
  if (elapsed_ticks > 1u) app->overruns += elapsed_ticks - 1u;
  foot_hal_gpio_write(FOOT_PIN_LED, (app->tick_count / 500u) % 2u == 0u);
  foot_hal_watchdog_kick();
}
