/* Quaternion helpers of the complementary filter. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "foot/quat.h"
#include "test_helpers.h"

static void test_rotate_matches_axis_angle(void **state) {
  (void)state;
  foot_quat q = quat_axis_angle(0, 0, 1, 90.0 * DEG);
  const float x[3] = {1, 0, 0};
  float y[3];
  foot_quat_rotate(q, x, y);
  assert_near(y[0], 0.0, 1e-6);
  assert_near(y[1], 1.0, 1e-6);
  assert_near(y[2], 0.0, 1e-6);
}

static void test_from_rotvec_small_and_large(void **state) {
  (void)state;
  const float small[3] = {1e-5f, 0, 0}, big[3] = {0, 0, 3.0f};
  assert_near(quat_angle(foot_quat_from_rotvec(small)), 1e-5, 1e-9);
  foot_quat q = foot_quat_from_rotvec(big);
  assert_near(quat_angle(q), 3.0, 1e-5);
  assert_near(q.z, sin(1.5), 1e-6);
}

static void test_two_vectors_general_and_opposite(void **state) {
  (void)state;
  const float u[3] = {0.2f, -0.4f, 0.9f}, up[3] = {0, 0, 1}, down[3] = {0, 0, -1};
  float r[3];
  foot_quat_rotate(foot_quat_from_two_vectors(u, up), u, r);
  double n = sqrt(0.04 + 0.16 + 0.81);
  assert_near(r[0], 0.0, 1e-6);
  assert_near(r[1], 0.0, 1e-6);
  assert_near(r[2], n, 1e-6);
  foot_quat flip = foot_quat_from_two_vectors(up, down);
  foot_quat_rotate(flip, up, r);
  assert_near(r[2], -1.0, 1e-6);
  const float x[3] = {1, 0, 0}, mx[3] = {-1, 0, 0};
  foot_quat_rotate(foot_quat_from_two_vectors(x, mx), x, r);
  assert_near(r[0], -1.0, 1e-6);
}

static void test_slerp_identity_scales_angle(void **state) {
  (void)state;
  foot_quat q = quat_axis_angle(0.6, 0.8, 0, 40.0 * DEG);
  foot_quat h = foot_quat_slerp_identity(q, 0.25f);
  assert_near(quat_angle(h), 10.0 * DEG, 1e-6);
  assert_near(h.x / h.y, 0.75, 1e-5);       /* same axis */
  foot_quat neg = {-q.w, -q.x, -q.y, -q.z}; /* same rotation, other hemisphere */
  assert_near(quat_angle(foot_quat_slerp_identity(neg, 0.25f)), 10.0 * DEG, 1e-6);
  assert_near(foot_quat_slerp_identity(q, 0.0f).w, 1.0, 1e-7);
  assert_near(quat_distance(foot_quat_slerp_identity(q, 1.0f), q), 0.0, 1e-4);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_rotate_matches_axis_angle),
      cmocka_unit_test(test_from_rotvec_small_and_large),
      cmocka_unit_test(test_two_vectors_general_and_opposite),
      cmocka_unit_test(test_slerp_identity_scales_angle),
  };
  return cmocka_run_group_tests_name("firmware_quat", tests, NULL, NULL);
}
