#include "slip.hpp"

#include <cmath>

#include "outputs.hpp"
#include "sf/world/terrain.hpp"

namespace sf::bench {
namespace {

// p (world) in the frame of the surface under it: for variable_pitch, a point on plank a's
// side of the valley line (+x pitch, +y roll) turned back by the plank's rotation about that
// line (through the origin); every other terrain is static.
sf::world::Vec3 in_surface_frame(const sf::world::World& world, const sf::world::Vec3& p) {
  const auto& t = world.terrain();
  if (t.type != sf::world::TerrainType::variable_pitch) return p;
  const bool pitch = t.direction == sf::world::SlopeDirection::pitch;
  if ((pitch ? p[0] : p[1]) <= 0.0) return p;
  double pos[3], q[4];
  sf::world::variable_plank_pose(t, plank_a_slope_deg(world), pos, q);
  // v' = conj(q) v conj(q)^-1, as v + 2 w (u x v) + 2 u x (u x v) with u = -q.xyz
  const double w = q[0], u[3] = {-q[1], -q[2], -q[3]};
  const double c1[3] = {u[1] * p[2] - u[2] * p[1], u[2] * p[0] - u[0] * p[2],
                        u[0] * p[1] - u[1] * p[0]};
  const double c2[3] = {u[1] * c1[2] - u[2] * c1[1], u[2] * c1[0] - u[0] * c1[2],
                        u[0] * c1[1] - u[1] * c1[0]};
  return {p[0] + 2 * (w * c1[0] + c2[0]), p[1] + 2 * (w * c1[1] + c2[1]),
          p[2] + 2 * (w * c1[2] + c2[2])};
}

}  // namespace

void SlipDetector::update(const sf::world::World& world) {
  const double t_s = world.time_ns() * 1e-9;
  if (t_s < kAnchorS) return;
  for (int l = 0; l < sf::world::kLegs; ++l) {
    const sf::world::FootTruth f = world.foot(l);
    if (!f.in_contact) continue;  // a lifted foot neither anchors nor slides
    const sf::world::Vec3 p = in_surface_frame(world, f.sole_pos_m);
    if (!anchored_[l]) {
      anchor_[l] = p;
      anchored_[l] = true;
      continue;
    }
    const double d = std::sqrt((p[0] - anchor_[l][0]) * (p[0] - anchor_[l][0]) +
                               (p[1] - anchor_[l][1]) * (p[1] - anchor_[l][1]) +
                               (p[2] - anchor_[l][2]) * (p[2] - anchor_[l][2]));
    slide_max_m[l] = std::max(slide_max_m[l], d);
    if (d > kSlipM && onset_s[l] < 0) {
      onset_s[l] = t_s;
      slope_at_slip_deg[l] = plank_a_slope_deg(world);
    }
  }
}

}  // namespace sf::bench
