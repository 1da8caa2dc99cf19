/* A whole foot on the native port for application tests: both MPU-9250 models, the
 * ADS131M06 model, the config page, and a host side that encodes and decodes frames with
 * the protocol library (sf_frame_*: generated codec + E2E + range checks). */
#ifndef FOOT_BENCH_RIG_H
#define FOOT_BENCH_RIG_H

#include <stdbool.h>
#include <stdint.h>

#include "foot/app.h"
#include "model_ads131m06.h"
#include "model_mpu9250.h"
#include "sf/frame.h"

typedef struct {
  mpu_model sole, shank;
  ads_model adc;
  foot_app app;
  sf_frame_rx_t host_rx;
  uint8_t host_counter[0x800];
  uint32_t frames_seen[0x800];
  uint32_t host_errors; /* foot frames the host decoder rejected */
  double last[0x800][SF_MSG_MAX_SIGNALS];
  /* What rig_run ticks instead of the application (NULL: the application): another loop on
   * the same board, e.g. the bootloader's service on the bus (test_update.c). */
  void (*tick)(uint32_t elapsed_ticks);
} rig;

extern rig R;

/* Resets the board; writes a valid config page for node unless node == 0 (erased page). */
void rig_boot(uint8_t node);
/* A reset: the application starts again on the flash as it is (sensor models keep running). */
void rig_restart(void);
/* Runs n ticks; every frame the foot sends is decoded by the host side. */
void rig_run(uint32_t ticks);
/* Value of signal `name` in the last decoded frame with this ID (fails if unknown). */
double rig_value(uint32_t id, const char *name);
/* Sends a host frame: signals by name, the rest 0; counter handled per ID. */
bool rig_send(uint32_t id, const char *const *names, const double *values, unsigned count);
/* A FwUpdateData frame (id) carrying len image bytes at offset, byte for byte. */
bool rig_send_chunk(uint32_t id, uint32_t offset, const uint8_t *data, uint8_t len);
/* A ParamRequest (op, id, value) to the foot's request ID and its ParamReply (the next tick;
 * a save: when the page is written): returns the reply's value, *status its status. */
double rig_param(uint32_t request_id, uint8_t op, uint16_t id, double value, double *status);
/* Sets the ADC model's bridge codes for a wrench under the nominal calibration. */
void rig_set_wrench(double fx, double fy, double fz, double mx, double my, double mz);

#endif
