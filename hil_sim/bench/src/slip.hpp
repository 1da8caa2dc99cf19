// Slip of each foot over the terrain (paper Figs. 8 and 12), from the simulator's truth.
//
// Slip is sliding at the contact: the tangential motion of the sole's material point under the
// contact (the force-weighted contact point) over the surface's material point there (the
// ramping plank of variable_pitch turns with its slope, so a foot resting on it does not
// slip). Per control tick the sole body's rigid motion carries last tick's contact point to
// its new place, the surface's motion carries its own; the part of the difference in the
// surface plane is the tick's slide.
// Rotation of the shank about the ankle does not move the sole; a sole rolling onto its edge
// (ankle at its stop, the sole tipping with the shank) turns about the contact edge, whose
// points do not move: neither is slip. That tipping is reported on its own, "sole not flat":
// the sole's z axis more than kNotFlatDeg off the contact normal while still in contact.
//
// Per foot: the net slide since the anchor (a vector sum over consecutive contact ticks; a
// foot lifted and set down elsewhere has not slid), slip onset when it first exceeds kSlipM,
// the tangential-to-normal force ratio F_par/F_perp of the terrain's force on the sole where
// that slide began (the first tick of the run of ticks faster than kSlidingMps that ended in
// the onset: the static limit, before the load shifts off the sliding foot), and the creep:
// the sliding path covered at force ratios below kCreepFraction x the configured friction,
// i.e. sliding that Coulomb friction would not allow.
#pragma once

#include <array>

#include "sf/world/world.hpp"

namespace sf::bench {

// One foot at one control tick (simulator truth, world axes).
struct SoleSample {
  bool in_contact = false;
  sf::world::Vec3 sole_pos_m{};
  sf::world::Quat sole_quat{1, 0, 0, 0};
  sf::world::Vec3 contact_point_m{}, contact_normal{0, 0, 1};  // normal out of the terrain
  sf::world::Vec3 contact_force_n{};                           // terrain on the sole
  bool ankle_at_stop = false;                                  // pitch or roll at its end stop
  // The surface under the contact (0: static terrain; 1: the variable plank) and its
  // rotation about a line through the world origin (the valley line; identity if static).
  int surface_id = 0;
  sf::world::Quat surface_quat{1, 0, 0, 0};
};

// What the detector found for one foot (summary.json feet_at_end.<leg>, hil_sim/README.md).
struct FootSlip {
  double onset_s = -1.0;           // first time the net slide exceeded kSlipM (-1: never)
  double slope_at_onset_deg = 0;   // plank a's slope then
  double slide_start_s = -1.0;     // where the sliding that reached the onset began
  double ratio_at_onset = 0;       // F_par / F_perp at slide_start_s (at onset if it crept)
  double slide_max_m = 0;          // largest net slide from the anchor
  double path_m = 0;               // sliding path (sum of |slide| per tick) in contact
  double creep_m = 0;              // the part of path_m at ratios below kCreepFraction x mu
  double not_flat_onset_s = -1.0;  // first time the sole tilted kNotFlatDeg off the surface
  double slope_at_not_flat_deg = 0;
  bool ankle_at_stop_at_not_flat = false;
  double tilt_max_deg = 0;  // largest sole tilt against the contact normal in contact
  // This tick: speed of the contact patch over the surface [m/s] (0 out of contact), sole
  // tilt [deg] (truth.csv <LEG>_slip_mps, <LEG>_sole_tilt_deg).
  double speed_mps = 0, tilt_deg = 0;
};

class SlipDetector {
 public:
  // footd holds the joints >= 0.5 s, blends into the WBC over 0.25 s, and the WBC then moves
  // the CoM for about a second: motion before this is settling, not slip.
  static constexpr double kAnchorS = 2.0;
  static constexpr double kSlipM = 0.02;
  static constexpr double kNotFlatDeg = 5.0;
  static constexpr double kCreepFraction = 0.9;
  static constexpr double kSlidingMps = 0.01;  // contact patch speed counted as sliding
  // An ankle within this of its stop is at the stop (the stops are stiff: < 0.5 deg past).
  static constexpr double kAtStopDeg = 1.0;

  explicit SlipDetector(double friction) : friction_(friction) {}

  // Once per control tick (dt_s after the previous one), per leg; slope_deg: plank a's slope.
  void update(double t_s, double dt_s, int leg, const SoleSample &s, double slope_deg);

  const FootSlip &foot(int leg) const { return feet_[static_cast<size_t>(leg)]; }
  double friction() const { return friction_; }

 private:
  struct Previous {
    bool valid = false;
    sf::world::Vec3 sole_pos{}, contact_point{};
    sf::world::Quat sole_quat{1, 0, 0, 0}, surface_quat{1, 0, 0, 0};
    int surface_id = 0;
    double sliding_since_s = -1.0, ratio_then = 0.0;  // the current run of sliding ticks
  };
  double friction_;
  std::array<FootSlip, sf::world::kLegs> feet_{};
  std::array<Previous, sf::world::kLegs> prev_{};
  std::array<sf::world::Vec3, sf::world::kLegs> slide_{};  // net slide, surface axes
};

// The sample of one leg from the world's truth (surface frame of the variable plank included).
SoleSample sole_sample(const sf::world::World &world, const sf::world::FootTruth &foot);

}  // namespace sf::bench
