/* Contact state from the measured normal force with hysteresis, combined with the host's
 * stance/swing hint (protocol/README.md, ContactHint):
 *   no hint:      stance above on_n, swing below off_n (hysteresis in between)
 *   hint swing:   stance only while Fz > on_n (no latching: a swing foot brushing an
 *                 obstacle is still seen, but the expected swing is not held as stance)
 *   hint stance:  stance while Fz > off_n (the planned touchdown needs less evidence)
 *   no valid wrench: the hint if there is one, else unknown.
 * A hint older than FOOT_CONTACT_HINT_TIMEOUT_MS counts as none. */
#ifndef FOOT_CONTACT_H
#define FOOT_CONTACT_H

#include <stdbool.h>
#include <stdint.h>
#include "sf/protocol.h" /* the wire values of these enums */

#define FOOT_CONTACT_HINT_TIMEOUT_MS 100u

typedef enum {
  FOOT_CONTACT_SWING = SF_CONTACT_SWING,
  FOOT_CONTACT_STANCE = SF_CONTACT_STANCE,
  FOOT_CONTACT_UNKNOWN = SF_CONTACT_UNKNOWN
} foot_contact_state;
typedef enum {
  FOOT_HINT_NONE = SF_HINT_NONE,
  FOOT_HINT_SWING = SF_HINT_SWING,
  FOOT_HINT_STANCE = SF_HINT_STANCE
} foot_contact_hint;

typedef struct {
  float on_n, off_n;
  foot_contact_state state;
  bool force_stance;      /* the hysteresis state of the force alone */
  foot_contact_hint hint; /* as last received */
  uint64_t hint_time_us;
} foot_contact;

void foot_contact_init(foot_contact *c, float on_n, float off_n);
void foot_contact_set_hint(foot_contact *c, foot_contact_hint hint, uint64_t now_us);
/* The hint in use now (NONE once it timed out). */
foot_contact_hint foot_contact_active_hint(const foot_contact *c, uint64_t now_us);
foot_contact_state foot_contact_update(foot_contact *c, float normal_force_n, bool wrench_valid, uint64_t now_us);

#endif
