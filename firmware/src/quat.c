#include "foot/quat.h"

#include <math.h>

foot_quat foot_quat_mul(foot_quat a, foot_quat b) {
  return (foot_quat){
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
  };
}

foot_quat foot_quat_normalize(foot_quat q) {
  float n = sqrtf(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (n <= 0.0f) return foot_quat_identity();
  float s = 1.0f / n;
  return (foot_quat){q.w * s, q.x * s, q.y * s, q.z * s};
}

void foot_quat_rotate(foot_quat q, const float v[3], float out[3]) {
  /* v + 2 r x (r x v + w v), r = vector part: 15 multiplies instead of two products. */
  float tx = 2.0f * (q.y * v[2] - q.z * v[1]);
  float ty = 2.0f * (q.z * v[0] - q.x * v[2]);
  float tz = 2.0f * (q.x * v[1] - q.y * v[0]);
  out[0] = v[0] + q.w * tx + (q.y * tz - q.z * ty);
  out[1] = v[1] + q.w * ty + (q.z * tx - q.x * tz);
  out[2] = v[2] + q.w * tz + (q.x * ty - q.y * tx);
}

/* Below this half angle the series below are exact to float precision (the first
 * omitted terms are < 1e-10), and the 1 kHz gyro steps (<= 0.035 rad at 2000 dps) always
 * take this path: no sinf/cosf in the filter's common case. */
#define SMALL_HALF_ANGLE 0.05f

foot_quat foot_quat_from_rotvec(const float theta[3]) {
  float angle2 = theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2];
  float h2 = 0.25f * angle2; /* (angle / 2)^2 */
  float c, k;                /* cos(angle / 2), sin(angle / 2) / angle */
  if (h2 < SMALL_HALF_ANGLE * SMALL_HALF_ANGLE) {
    c = 1.0f - h2 * (0.5f - h2 * (1.0f / 24.0f));
    k = 0.5f * (1.0f - h2 * ((1.0f / 6.0f) - h2 * (1.0f / 120.0f)));
  } else {
    float angle = sqrtf(angle2);
    c = cosf(0.5f * angle);
    k = sinf(0.5f * angle) / angle;
  }
  return (foot_quat){c, theta[0] * k, theta[1] * k, theta[2] * k};
}

foot_quat foot_quat_from_two_vectors(const float u[3], const float v[3]) {
  float nu = sqrtf(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  float nv = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (nu <= 0.0f || nv <= 0.0f) return foot_quat_identity();
  float inv = 1.0f / (nu * nv); /* one divide (14 cycles on the M4F) instead of four */
  float d = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) * inv;
  float cx = (u[1] * v[2] - u[2] * v[1]) * inv;
  float cy = (u[2] * v[0] - u[0] * v[2]) * inv;
  float cz = (u[0] * v[1] - u[1] * v[0]) * inv;
  if (d < -0.999999f) {
    /* Opposite vectors: a half turn about any axis perpendicular to u; cross u with the
     * coordinate axis it is least aligned with. */
    foot_quat q = fabsf(u[0]) < 0.9f * nu ? (foot_quat){0.0f, 0.0f, u[2], -u[1]} : (foot_quat){0.0f, -u[2], 0.0f, u[0]};
    return foot_quat_normalize(q);
  }
  /* Half-angle form: q = [1 + d, u x v] normalised. */
  return foot_quat_normalize((foot_quat){1.0f + d, cx, cy, cz});
}

foot_quat foot_quat_slerp_identity(foot_quat q, float t) {
  if (q.w < 0.0f) q = (foot_quat){-q.w, -q.x, -q.y, -q.z}; /* short path */
  float s = sqrtf(q.x * q.x + q.y * q.y + q.z * q.z);
  if (s < 1e-9f) return foot_quat_identity();
  float ratio = s / q.w, half, ht, sin_ht, cos_ht;
  if (q.w > 0.0f && ratio < SMALL_HALF_ANGLE) {
    /* Small correction (the usual case): atan, sin and cos by their series. */
    float r2 = ratio * ratio;
    half = ratio * (1.0f - r2 * ((1.0f / 3.0f) - r2 * ((1.0f / 5.0f) - r2 * (1.0f / 7.0f))));
    ht = half * t;
    float h2 = ht * ht;
    sin_ht = ht * (1.0f - h2 * ((1.0f / 6.0f) - h2 * (1.0f / 120.0f)));
    cos_ht = 1.0f - h2 * (0.5f - h2 * (1.0f / 24.0f));
  } else {
    half = atan2f(s, q.w);
    ht = half * t;
    sin_ht = sinf(ht);
    cos_ht = cosf(ht);
  }
  float k = sin_ht / s;
  return (foot_quat){cos_ht, q.x * k, q.y * k, q.z * k};
}
