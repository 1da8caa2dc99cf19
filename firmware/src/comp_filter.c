#include "foot/comp_filter.h"

#include <math.h>
#include <string.h>

static const float world_up[3] = {0.0f, 0.0f, 1.0f};

void foot_cf_params_default(foot_cf_params *p) {
  p->stance = (foot_cf_gains){0.001f, 0.02f};
  p->swing = (foot_cf_gains){0.0f, 0.005f};
  p->beta_a_g = 0.1f;
}

void foot_cf_reset(foot_cf *f) {
  memset(f, 0, sizeof *f);
  f->q = foot_quat_identity();
}

static void initialise(foot_cf *f, const float accel_g[3]) {
  for (int i = 0; i < 3; ++i) f->init_sum_g[i] += accel_g[i];
  if (++f->init_count < FOOT_CF_INIT_SAMPLES) return;
  /* Attitude that maps the mean measured gravity onto W' z; yaw starts at zero. */
  f->q = foot_quat_from_two_vectors(f->init_sum_g, world_up);
  f->initialised = true;
}

bool foot_cf_propagate(foot_cf *f, const foot_cf_params *p, bool stance, const float gyro_radps[3],
                       const float accel_g[3], float dt_s) {
  if (!f->initialised) {
    initialise(f, accel_g);
    return false;
  }
  const foot_cf_gains *g = stance ? &p->stance : &p->swing;
  float rate[3], step[3];
  for (int i = 0; i < 3; ++i) {
    f->bias_radps[i] = (1.0f - g->alpha_b) * f->bias_radps[i] + g->alpha_b * gyro_radps[i];
    rate[i] = gyro_radps[i] - f->bias_radps[i];
    step[i] = rate[i] * dt_s;
  }
  f->q = foot_quat_normalize(foot_quat_mul(f->q, foot_quat_from_rotvec(step)));
  return true;
}

void foot_cf_correct(foot_cf *f, const foot_cf_params *p, bool stance, const float accel_g[3]) {
  const foot_cf_gains *g = stance ? &p->stance : &p->swing;
  float norm = sqrtf(accel_g[0] * accel_g[0] + accel_g[1] * accel_g[1] + accel_g[2] * accel_g[2]);
  f->accel_accepted = fabsf(norm - 1.0f) <= p->beta_a_g;
  if (!f->accel_accepted) return;
  float a_world[3];
  foot_quat_rotate(f->q, accel_g, a_world);
  foot_quat dq_acc = foot_quat_from_two_vectors(a_world, world_up);
  foot_quat dq_corr = foot_quat_slerp_identity(dq_acc, g->alpha_a);
  f->q = foot_quat_normalize(foot_quat_mul(dq_corr, f->q));
}
