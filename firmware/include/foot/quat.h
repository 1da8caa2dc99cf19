/* Unit quaternions (Hamilton, w first, float32) for the complementary filter.
 * q rotates vectors from a body frame B to a world frame W: v_W = q (x) v_B (x) q*. */
#ifndef FOOT_QUAT_H
#define FOOT_QUAT_H

typedef struct {
  float w, x, y, z;
} foot_quat;

static inline foot_quat foot_quat_identity(void) { return (foot_quat){1.0f, 0.0f, 0.0f, 0.0f}; }
foot_quat foot_quat_mul(foot_quat a, foot_quat b);
foot_quat foot_quat_normalize(foot_quat q);
/* v_W = q (x) v (x) q* */
void foot_quat_rotate(foot_quat q, const float v[3], float out[3]);
/* Rotation by the rotation vector theta (axis * angle, rad): exp(theta / 2). */
foot_quat foot_quat_from_rotvec(const float theta[3]);
/* Shortest-arc rotation taking direction u onto direction v (need not be unit length). */
foot_quat foot_quat_from_two_vectors(const float u[3], const float v[3]);
/* SLERP from the identity to q with coefficient t in [0, 1]: q^t on the short path. */
foot_quat foot_quat_slerp_identity(foot_quat q, float t);

#endif
