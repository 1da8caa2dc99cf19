/* Little-endian byte access independent of the host's byte order and alignment. */
#ifndef FOOT_LE_H
#define FOOT_LE_H

#include <stdint.h>
#include <string.h>

static inline uint16_t foot_le16(const uint8_t *p) { return (uint16_t)(p[0] | (p[1] << 8)); }
static inline uint32_t foot_le32(const uint8_t *p) {
  return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}
static inline void foot_put_le16(uint8_t *p, uint16_t v) {
  p[0] = (uint8_t)v;
  p[1] = (uint8_t)(v >> 8);
}
static inline void foot_put_le32(uint8_t *p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = (uint8_t)(v >> (8 * i));
}
static inline float foot_le_f32(const uint8_t *p) {
  uint32_t u = foot_le32(p);
  float f;
  memcpy(&f, &u, sizeof f);
  return f;
}
static inline void foot_put_le_f32(uint8_t *p, float f) {
  uint32_t u;
  memcpy(&u, &f, sizeof u);
  foot_put_le32(p, u);
}

#endif
