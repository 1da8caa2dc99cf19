#include "foot/contact.h"

void foot_contact_init(foot_contact *c, float on_n, float off_n) {
  c->on_n = on_n;
  c->off_n = off_n;
  c->state = FOOT_CONTACT_UNKNOWN;
  c->force_stance = false;
  c->hint = FOOT_HINT_NONE;
  c->hint_time_us = 0;
}

void foot_contact_set_hint(foot_contact *c, foot_contact_hint hint, uint64_t now_us) {
  c->hint = hint;
  c->hint_time_us = now_us;
}

foot_contact_hint foot_contact_active_hint(const foot_contact *c, uint64_t now_us) {
  if (c->hint == FOOT_HINT_NONE) return FOOT_HINT_NONE;
  return now_us - c->hint_time_us <= FOOT_CONTACT_HINT_TIMEOUT_MS * 1000u ? c->hint : FOOT_HINT_NONE;
}

foot_contact_state foot_contact_update(foot_contact *c, float fz_n, bool wrench_valid, uint64_t now_us) {
  foot_contact_hint hint = foot_contact_active_hint(c, now_us);
  if (!wrench_valid) {
    c->state = hint == FOOT_HINT_STANCE  ? FOOT_CONTACT_STANCE
               : hint == FOOT_HINT_SWING ? FOOT_CONTACT_SWING
                                         : FOOT_CONTACT_UNKNOWN;
    return c->state;
  }
  if (c->force_stance ? fz_n < c->off_n : fz_n > c->on_n) c->force_stance = !c->force_stance;
  bool stance;
  switch (hint) {
    case FOOT_HINT_SWING: stance = fz_n > c->on_n; break;
    case FOOT_HINT_STANCE: stance = fz_n > c->off_n; break;
    default: stance = c->force_stance; break;
  }
  c->state = stance ? FOOT_CONTACT_STANCE : FOOT_CONTACT_SWING;
  return c->state;
}
