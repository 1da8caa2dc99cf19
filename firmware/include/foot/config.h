/* Node configuration and F/T calibration stored in an A/B pair of flash pages (BOARD.md,
 * layout version 1): page A is the last flash page, page B the one before. A page that is
 * erased, has the wrong magic, version or length, a bad CRC or an implausible value is
 * rejected. The foot boots from the valid page with the newer sequence number (payload bytes
 * 2-3, serial-number arithmetic; A on a tie); with neither valid it runs on built-in
 * defaults and raises the config fault flag. A save always writes the page not in use, so
 * a failed or interrupted save leaves the previous config (node ID, calibration) intact. */
#ifndef FOOT_CONFIG_H
#define FOOT_CONFIG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "foot/hal.h"

#define FOOT_CONFIG_ADDR 0x0807F800u   /* page A */
#define FOOT_CONFIG_B_ADDR 0x0807F000u /* page B */
#define FOOT_CONFIG_MAGIC 0x46435346u  /* "FSCF" in memory order */
#define FOOT_CONFIG_VERSION 1u
#define FOOT_CONFIG_PAYLOAD_BYTES 180u
#define FOOT_CONFIG_PAGE_BYTES (8u + FOOT_CONFIG_PAYLOAD_BYTES + 4u)
#define FOOT_NODE_LF 1u
#define FOOT_NODE_RH 4u

typedef struct {
  uint8_t node_id;        /* 1 LF, 2 RF, 3 LH, 4 RH */
  float cal[36];          /* C, row-major: N and Nm per normalised bridge unit */
  float bridge_offset[6]; /* x0, normalised units */
  float contact_on_n;     /* normal force rising above it: stance */
  float contact_off_n;    /* falling below it: swing */
} foot_config;

typedef enum {
  FOOT_CONFIG_OK = 0,
  FOOT_CONFIG_ERASED,
  FOOT_CONFIG_BAD_MAGIC,
  FOOT_CONFIG_BAD_VERSION,
  FOOT_CONFIG_BAD_LENGTH,
  FOOT_CONFIG_BAD_CRC,
  FOOT_CONFIG_BAD_VALUE, /* node ID out of 1..4, non-finite number, off >= on threshold */
} foot_config_status;

typedef enum { FOOT_CONFIG_PAGE_A = 0, FOOT_CONFIG_PAGE_B = 1, FOOT_CONFIG_PAGE_NONE = 2 } foot_config_page;

/* Node 1, nominal calibration: C = diag(800, 800, 2000, 20, 20, 20), i.e. the sensor range
 * (400 N, 400 N, 1000 N, 10 Nm) at half of the ADC full scale; x0 = 0; thresholds 40/20 N. */
void foot_config_defaults(foot_config *cfg);

bool foot_config_valid(const foot_config *cfg);

/* Parses a page image (len bytes available). On any error *cfg holds the defaults. */
foot_config_status foot_config_parse(const uint8_t *page, size_t len, foot_config *cfg);

/* Writes the page image (FOOT_CONFIG_PAGE_BYTES) with magic, version, length, sequence and CRC. */
void foot_config_serialize_seq(const foot_config *cfg, uint16_t sequence, uint8_t page[FOOT_CONFIG_PAGE_BYTES]);

/* Sequence number of a page image (meaningful for a page that parses OK). */
uint16_t foot_config_sequence(const uint8_t page[FOOT_CONFIG_PAGE_BYTES]);

/* Reads both pages and loads the newer valid one; *page (may be NULL) says which, NONE when
 * the defaults are in use. Returns OK when a page was valid, else the reason of page A. */
foot_config_status foot_config_load_pair(foot_config *cfg, foot_config_page *page);

/* Writes cfg into the page of the pair that is not in use (sequence + 1): erase, program,
 * read back. The page in use is never touched, so on any failure the previous config still
 * boots. *written (may be NULL) is the page now in use (unchanged on failure). Blocks for
 * one page erase (~22 ms on silicon) plus 24 double-word programs: for tools and tests; the
 * running foot saves with foot_config_save_start/step. */
foot_hal_status foot_config_save_pair(const foot_config *cfg, foot_config_page *written);

/* The same save in the background, for the running foot: start erases the target page
 * (returns at once), then one step per loop tick polls the erase and programs the page
 * 64 bytes at a time (~0.7 ms each on silicon) and reads it back: FOOT_HAL_BUSY until the
 * last step, which returns the result (and sets *written on success). */
#define FOOT_CONFIG_PROGRAM_BYTES_PER_STEP 64u
typedef struct {
  bool active, erasing;
  foot_config_page target;
  uint16_t programmed; /* bytes of page already programmed */
  uint8_t page[FOOT_CONFIG_PAGE_BYTES];
} foot_config_save_job;
foot_hal_status foot_config_save_start(foot_config_save_job *job, const foot_config *cfg);
foot_hal_status foot_config_save_step(foot_config_save_job *job, foot_config_page *written);

#endif
