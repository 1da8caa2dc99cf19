#include "slip.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "outputs.hpp"
#include "sf/world/terrain.hpp"

namespace sf::bench {
namespace {

using sf::world::Quat;
using sf::world::Vec3;

constexpr double kRadToDeg = 57.29577951308232;

Vec3 rotate(const Quat &q, const Vec3 &v) {
  Vec3 r;
  mju_rotVecQuat(r.data(), v.data(), q.data());
  return r;
}
Quat conj(const Quat &q) { return {q[0], -q[1], -q[2], -q[3]}; }
Quat mul(const Quat &a, const Quat &b) {
  Quat r;
  mju_mulQuat(r.data(), a.data(), b.data());
  return r;
}
Vec3 sub(const Vec3 &a, const Vec3 &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 add(const Vec3 &a, const Vec3 &b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
double dot(const Vec3 &a, const Vec3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3 &a) { return std::sqrt(dot(a, a)); }
Vec3 scaled(const Vec3 &a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
Vec3 tangential(const Vec3 &v, const Vec3 &n) { return sub(v, scaled(n, dot(v, n))); }

}  // namespace

void SlipDetector::update(double t_s, double dt_s, int leg, const SoleSample &s, double slope_deg) {
  FootSlip &f = feet_[static_cast<size_t>(leg)];
  Previous &prev = prev_[static_cast<size_t>(leg)];
  f.speed_mps = 0.0;
  f.tilt_deg = 0.0;
  if (!s.in_contact) {  // a lifted foot neither slides nor tilts on the surface
    prev.valid = false;
    prev.sliding_since_s = -1.0;
    return;
  }
  const Vec3 &n = s.contact_normal;
  const Vec3 sole_z = rotate(s.sole_quat, {0.0, 0.0, 1.0});
  f.tilt_deg = std::acos(std::clamp(dot(sole_z, n), -1.0, 1.0)) * kRadToDeg;
  if (t_s < kAnchorS) return;  // settling: neither slip nor tilt is tracked yet
  f.tilt_max_deg = std::max(f.tilt_max_deg, f.tilt_deg);
  if (f.tilt_deg > kNotFlatDeg && f.not_flat_onset_s < 0.0) {
    f.not_flat_onset_s = t_s;
    f.slope_at_not_flat_deg = slope_deg;
    f.ankle_at_stop_at_not_flat = s.ankle_at_stop;
  }
  if (prev.valid) {
    // Where the sole's rigid motion since last tick took the material point that was under
    // the contact then (x + R R_prev^T (c_prev - x_prev)), against where the surface's motion
    // took its point there (a contact that crossed onto the other plank: the surface's turn
    // in one tick is < 0.1 mm at the ramp's 1 deg/s, taken as none).
    const Quat sole_turn = mul(s.sole_quat, conj(prev.sole_quat));
    const Vec3 sole_moved = add(s.sole_pos_m, rotate(sole_turn, sub(prev.contact_point, prev.sole_pos)));
    const Vec3 surface_moved = s.surface_id == prev.surface_id
                                   ? rotate(mul(s.surface_quat, conj(prev.surface_quat)), prev.contact_point)
                                   : prev.contact_point;
    const Vec3 slide = tangential(sub(sole_moved, surface_moved), n);
    const double step_m = norm(slide);
    Vec3 &net = slide_[static_cast<size_t>(leg)];  // summed in the surface's axes
    net = add(net, rotate(conj(s.surface_quat), slide));
    const double net_m = norm(net);
    const double normal_n = dot(s.contact_force_n, n);
    const double ratio = normal_n > 0.0 ? norm(tangential(s.contact_force_n, n)) / normal_n : 0.0;
    f.speed_mps = dt_s > 0.0 ? step_m / dt_s : 0.0;
    if (f.speed_mps <= kSlidingMps) {
      prev.sliding_since_s = -1.0;
    } else if (prev.sliding_since_s < 0.0) {
      prev.sliding_since_s = t_s;
      prev.ratio_then = ratio;
    }
    f.path_m += step_m;
    if (ratio < kCreepFraction * friction_) f.creep_m += step_m;
    f.slide_max_m = std::max(f.slide_max_m, net_m);
    if (net_m > kSlipM && f.onset_s < 0.0) {
      f.onset_s = t_s;
      f.slope_at_onset_deg = slope_deg;
      const bool slid = prev.sliding_since_s >= 0.0;
      f.slide_start_s = slid ? prev.sliding_since_s : t_s;
      f.ratio_at_onset = slid ? prev.ratio_then : ratio;
    }
  }
  prev.valid = true;
  prev.sole_pos = s.sole_pos_m;
  prev.contact_point = s.contact_point_m;
  prev.sole_quat = s.sole_quat;
  prev.surface_quat = s.surface_quat;
  prev.surface_id = s.surface_id;
}

SoleSample sole_sample(const sf::world::World &world, const sf::world::FootTruth &foot) {
  SoleSample s;
  s.in_contact = foot.in_contact;
  s.sole_pos_m = foot.sole_pos_m;
  s.sole_quat = foot.sole_quat;
  s.contact_point_m = foot.contact_point_m;
  s.contact_normal = foot.contact_normal;
  s.contact_force_n = foot.contact_force_n;
  const double margin_rad = SlipDetector::kAtStopDeg / kRadToDeg;
  s.ankle_at_stop = std::fabs(foot.ankle_pitch_rad) > foot.ankle_pitch_stop_rad - margin_rad ||
                    std::fabs(foot.ankle_roll_rad) > foot.ankle_roll_stop_rad - margin_rad;
  // variable_pitch: a contact on plank a's side of the valley line (+x pitch, +y roll) is on
  // the plank that turns about that line; every other surface is static.
  const auto &t = world.terrain();
  if (t.type == sf::world::TerrainType::variable_pitch) {
    const bool pitch = t.direction == sf::world::SlopeDirection::pitch;
    if ((pitch ? foot.contact_point_m[0] : foot.contact_point_m[1]) > 0.0) {
      double pos[3];
      sf::world::variable_plank_pose(t, plank_a_slope_deg(world), pos, s.surface_quat.data());
      s.surface_id = 1;
    }
  }
  return s;
}

}  // namespace sf::bench
