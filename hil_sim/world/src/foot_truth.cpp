// Ideal sensor readings and contact state of one sensorized foot, from MuJoCo's sensors
// (computed in the last step's forward pass) and its contact list.
#include <mujoco/mujoco.h>

#include <cmath>

#include "sf/world/world.hpp"
#include "world_ids.hpp"

namespace sf::world {
namespace {

// out = R^T v for a row-major 3x3 rotation matrix R (world -> local).
Vec3 to_local(const double *r, const Vec3 &v) {
  return {r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
          r[2] * v[0] + r[5] * v[1] + r[8] * v[2]};
}
Vec3 to_world(const double *r, const double *v) {
  return {r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
          r[6] * v[0] + r[7] * v[1] + r[8] * v[2]};
}
Vec3 vec(const double *p) { return {p[0], p[1], p[2]}; }

}  // namespace

FootTruth World::foot(int leg) const {
  if (leg < 0 || leg >= kLegs) throw WorldError("world: leg index out of range");
  const Ids::Leg &g = ids_->legs[leg];
  const double *s = data_->sensordata;
  FootTruth t;
  t.sole_specific_force_mps2 = vec(s + g.sole_acc);
  t.sole_angular_rate_radps = vec(s + g.sole_gyro);
  t.shank_specific_force_mps2 = vec(s + g.shank_acc);
  t.shank_angular_rate_radps = vec(s + g.shank_gyro);

  // MuJoCo's force/torque sensors give the force the shank (parent) exerts on the ankle
  // subtree, in the site frame (ankle frame A). The foot pushes back with the opposite
  // wrench; express it in the foot frame F: w_F = R_F^T R_A (-w_A).
  const double *ra = data_->site_xmat + 9 * g.ft_site;
  const double *rf = data_->site_xmat + 9 * g.foot_site;
  const double force_a[3] = {-s[g.force], -s[g.force + 1], -s[g.force + 2]};
  const double torque_a[3] = {-s[g.torque], -s[g.torque + 1], -s[g.torque + 2]};
  const Vec3 force_f = to_local(rf, to_world(ra, force_a));
  const Vec3 torque_f = to_local(rf, to_world(ra, torque_a));
  for (int i = 0; i < 3; ++i) {
    t.wrench[i] = force_f[i];
    t.wrench[3 + i] = torque_f[i];
  }

  for (int i = 0; i < 4; ++i) t.sole_quat[i] = data_->xquat[4 * g.sole_body + i];
  mju_mat2Quat(t.shank_quat.data(), data_->site_xmat + 9 * g.shank_site);
  t.ankle_pos_m = vec(data_->site_xpos + 3 * g.foot_site);
  t.sole_pos_m = vec(data_->xpos + 3 * g.sole_body);
  t.ankle_pitch_rad = data_->qpos[g.pitch_qpos];
  t.ankle_roll_rad = data_->qpos[g.roll_qpos];
  t.ankle_pitch_stop_rad = g.pitch_stop_rad;
  t.ankle_roll_stop_rad = g.roll_stop_rad;

  Vec3 normal{0, 0, 0}, point{0, 0, 0}, force{0, 0, 0};
  double total = 0.0;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact &con = data_->contact[c];
    if (con.geom1 != g.sole_geom && con.geom2 != g.sole_geom) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, c, f);
    if (f[0] <= 0.0) continue;
    // frame[0..2] points from geom1 to geom2; we want it out of the terrain into the sole
    const double sign = (con.geom2 == g.sole_geom) ? 1.0 : -1.0;
    // f: normal, then the two friction components along the frame's tangent rows (both cone
    // types), the force geom1 exerts on geom2
    for (int i = 0; i < 3; ++i) {
      normal[i] += sign * con.frame[i] * f[0];
      point[i] += con.pos[i] * f[0];
      force[i] += sign * (con.frame[i] * f[0] + con.frame[3 + i] * f[1] + con.frame[6 + i] * f[2]);
    }
    total += f[0];
  }
  if (total > 0.0) {
    const double n = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    for (int i = 0; i < 3; ++i) {
      t.contact_normal[i] = normal[i] / n;
      t.contact_point_m[i] = point[i] / total;
    }
    t.in_contact = true;
    t.normal_force_n = total;
    t.contact_force_n = force;
  }
  return t;
}

}  // namespace sf::world
