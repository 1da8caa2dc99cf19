// Slip of each foot over the terrain (paper Figs. 8 and 12): the sole body's position in the
// frame of the surface under it (the ramping plank of variable_pitch turns with its slope, so
// a foot resting on it is not a slip), anchored once the controller has settled, and the first
// time it has slid further than kSlipM from there. The sole body, not the contact point: the
// force-weighted contact point wanders over the 10 cm sole as the load shifts heel to toe.
#pragma once

#include <array>

#include "sf/world/world.hpp"

namespace sf::bench {

class SlipDetector {
 public:
  // footd holds the joints >= 0.5 s, blends into the WBC over 0.25 s, and the WBC then moves
  // the CoM for about a second: motion before this is settling, not slip.
  static constexpr double kAnchorS = 2.0;
  static constexpr double kSlipM = 0.02;

  // Once per control tick, after the physics steps.
  void update(const sf::world::World& world);

  // First time a foot slid kSlipM (-1: never), the slope of plank a then, and the largest
  // slide from the anchor over the run (0 for a foot never anchored).
  std::array<double, sf::world::kLegs> onset_s{-1, -1, -1, -1};
  std::array<double, sf::world::kLegs> slope_at_slip_deg{0, 0, 0, 0};
  std::array<double, sf::world::kLegs> slide_max_m{0, 0, 0, 0};

 private:
  std::array<sf::world::Vec3, sf::world::kLegs> anchor_{};
  std::array<bool, sf::world::kLegs> anchored_{};
};

}  // namespace sf::bench
