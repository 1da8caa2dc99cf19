/* Small helpers shared by the firmware tests. */
#ifndef FOOT_TEST_HELPERS_H
#define FOOT_TEST_HELPERS_H

#include <math.h>

#include "foot/quat.h"

#define DEG (3.14159265358979 / 180.0)

/* Asserts |a - b| <= tol with a message naming the values (cmocka has no float assert). */
#define assert_near(a, b, tol)                                                                \
  do {                                                                                        \
    double a_ = (double)(a), b_ = (double)(b), t_ = (double)(tol);                            \
    if (!(fabs(a_ - b_) <= t_)) fail_msg("%s = %.9g, expected %.9g +- %.3g", #a, a_, b_, t_); \
  } while (0)

/* Rotation by angle (rad) about a unit axis. */
static inline foot_quat quat_axis_angle(double ax, double ay, double az, double angle) {
  double s = sin(angle / 2.0);
  return (foot_quat){(float)cos(angle / 2.0), (float)(ax * s), (float)(ay * s), (float)(az * s)};
}

static inline foot_quat quat_conj(foot_quat q) { return (foot_quat){q.w, -q.x, -q.y, -q.z}; }

/* Rotation angle (rad) of q, in [0, pi]. */
static inline double quat_angle(foot_quat q) {
  double x = (double)q.x, y = (double)q.y, z = (double)q.z;
  double s = sqrt(x * x + y * y + z * z);
  return 2.0 * atan2(s, fabs((double)q.w));
}

/* Angle (rad) between two attitudes, sign-insensitive. */
static inline double quat_distance(foot_quat a, foot_quat b) { return quat_angle(foot_quat_mul(quat_conj(a), b)); }

#endif
