// Walking controller: turns a shaped velocity command into the WBC's reference and contact
// set, tick by tick, from the standing pose it takes over.
//
// - Base reference: the CoM's xy and the yaw integrate the command in the yaw frame (kept
//   within a leash of the measured CoM / yaw, so a blocked robot does not wind it up); the
//   CoM height is height_m above the terrain plane while trotting, the stand's while standing
//   (rate-limited between them), and roll / pitch follow that plane (low-pass), the plane
//   being fitted through the last stance foothold of every foot.
// - Stand -> trot: a trot balances on its diagonals, which cross at the footholds' centre, so
//   the CoM first moves over that centre (a standing robot may carry it anywhere inside its
//   feet: on 15 cm blocks the stand put 2/3 of the weight on the low feet, and each diagonal
//   pair then tipped the robot over its support line) and the footholds are planned around
//   the CoM from then on.
// - Legs: the trot schedule (gait.h) with reactive measures (paper, after [30]):
//     early touch-down: a swinging foot that senses contact past mid-swing becomes a contact;
//     late touch-down: a foot without contact at the end of its swing keeps moving down
//                      (at late_speed_mps, up to late_max_m) until it senses one; deep and
//                      fast enough for a blind step down off a 15 cm block: the diagonal pair
//                      it leaves standing cannot hold the body for long (measured, blocks
//                      walk: with 0.12 m the foot hung 2 cm above the ground and with 0.4 m/s
//                      it landed 0.38 s late, the body 0.33 m/s fast against 0.15 commanded);
//     lost foothold: a loaded stance foot that the WBC gives more than contact_lost_min_n and
//                    that senses itself free of the ground for contact_lost_s (it slid off an
//                    edge or a stone) leaves the contact set and reaches down like a late
//                    touch-down;
//     stumble: a swinging foot held back by more than stumble_lag_m from its reference along
//              the step (its toe caught on a step's face or a stone's flank, where the sole's
//              force is along the ground and no touch-down is sensed) is pulled back and up
//              by stumble_raise_m (twice that on a second stumble; at most
//              stumble_max_retries per step) over stumble_retract_s, then swings again from
//              there to its re-planned foothold;
//     slip: a stance foot the contact/slip estimator (contact_estimator.h) believes to be
//           slipping (p_slip above slip_probability for slip_confirm_s) gets the contact
//           damping slip_damping_per_s (a stiffer leg) for slip_hold_s where that is above the
//           stance feet's contact_damping_per_s; each onset is one slip event.
// - Loads: a foot about to lift is unloaded over unload_s (upper bound on its normal force
//   ramping down to lambda_min), a foot touching down is loaded over load_s from lambda_min.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "sf/host/gait.h"
#include "sf/host/robot_model.h"
#include "sf/host/swing.h"
#include "sf/host/velocity_command.h"
#include "sf/host/wbc.h"

namespace sf::host {

struct WalkingSettings {
  GaitSettings gait;
  FootholdSettings foothold;
  SwingSettings swing;
  // CoM above the terrain plane while trotting (reached from the stand's height at
  // height_rate_mps when a trot starts, and back to it when the trot ends). Measured on the
  // stones (both controllers): at the standing height, 0.46 m, 7 of 18 walks on seeds 1-9 and
  // 7 of 40 on held-out seeds 10-29 went to the end, at 0.42 m 11 and 16. Lower still the
  // stones walk no better and the stance feet slide on the tube's staves: the standard tube
  // walk's estimator drift (test_fig17_18, bound 5 cm) is 0.7 cm at 0.46 m, 2.3 at 0.44, 4.3 at
  // 0.42, 6.1 at 0.40 (host/README.md).
  double height_m = 0.42;
  double height_rate_mps = 0.1;
  double load_s = 0.03;             // touch-down: normal-force bound ramps up over this
  double unload_s = 0.03;           // lift-off: ... ramps down over this before the swing
  double full_load_n = 1000.0;      // bound of a fully loaded foot (not limiting)
  double late_max_m = 0.20;         // late touch-down: reach this far below the planned foothold
  double late_speed_mps = 0.8;      // ... at this speed (a swing descends its 0.1 m apex in ~0.12 s)
  double min_swing_fraction = 0.7;  // a postponed step's swing lasts at least this much of the nominal
  double late_after_s = 0.04;       // a touch-down this late counts as a late touch-down event
  double touchdown_lead_m = 0.01;   // swing aims this far below the terrain estimate
  double stumble_lag_m = 0.06;      // a swing foot this far behind its reference (xy) has stumbled (0: off)
  double stumble_raise_m = 0.1;     // ... is pulled up this much (per stumble of the step)
  double stumble_back_m = 0.02;     // ... and back along the step this much
  double stumble_retract_s = 0.12;  // ... over this long
  double stumble_swing_s = 0.3;     // ... and then swings again in this long
  double stumble_reach_m = 0.12;    // ... to a foothold at least this far past where it was caught
  int stumble_max_retries = 2;      // ... at most this often per step
  double contact_lost_s = 0.02;     // a loaded stance foot sensing itself free this long has lost its foothold (0: off)
  double contact_lost_min_n = 50.0;  // ... while given this much (a foot the others relieve senses little)
  double slip_probability = 0.5;     // the estimator's p_slip above which a stance foot slips
  double slip_confirm_s = 0.02;      // ... for this long (its single-tick spikes are not slips)
  // Every loaded stance foot's no-motion constraint is damped, J qdd + Jdot qd = -D v (the WBC
  // asks a foot that moves, landing, rolling or sliding, to come to rest within ~1/D instead of
  // keeping its velocity); a slip raises D to slip_damping_per_s where that is higher.
  double contact_damping_per_s = 100.0;
  double slip_damping_per_s = 100.0;
  double slip_hold_s = 0.3;
  double attitude_tau_s = 0.3;  // roll/pitch reference low-pass
  double max_tilt_rad = 0.35;   // |roll|, |pitch| reference limit
  double leash_m = 0.15;        // reference CoM xy at most this far from the measured CoM
  double yaw_leash_rad = 0.3;
  double centre_tolerance_m = 0.02;  // the trot starts once the CoM is this close over the footholds' centre
  double centre_timeout_s = 2.0;     // ... or after shifting this long (counted: centre_timeouts)
};

enum class LegPhase { kStance, kSwing, kLate };
const char *leg_phase_name(LegPhase p);

struct WalkingCounters {
  uint64_t steps = 0;
  uint64_t early_touchdowns = 0;
  uint64_t late_touchdowns = 0;
  uint64_t slips = 0;
  uint64_t contact_losses = 0;   // stance feet that lost their foothold
  uint64_t stumbles = 0;         // swing feet caught on an obstacle, swung again higher
  uint64_t centre_timeouts = 0;  // trots started with the CoM not yet over the footholds' centre
};

// What the feet sense, per leg (canonical order), each tick.
struct FootSensing {
  std::array<bool, kNumLegs> contact{};        // touching the ground (fresh, not latched)
  std::array<bool, kNumLegs> free{};           // positively not touching (false where the foot cannot tell)
  std::array<double, kNumLegs> p_slip{};       // the contact/slip estimator's slip probability
  std::array<double, kNumLegs> commanded_n{};  // normal force the WBC gave the foot last tick (0: none)
};

struct WalkingOutput {
  WbcReference ref;
  ContactMask in_contact{true, true, true, true};
  std::array<double, kNumLegs> max_normal_force_n{};
  std::array<double, kNumLegs> contact_damping_per_s{};
  std::array<LegPhase, kNumLegs> phase{};
};

class WalkingController {
 public:
  WalkingController(const WalkingSettings &s, double lambda_min_n, double gravity_mps2);

  // Takes over from the standing reference `stand` with the model's current state.
  void start(const RobotModel &model, const WbcReference &stand, double t_s);
  // The same from the model's current CoM and base orientation (tests, benchmarks).
  void start(const RobotModel &model, double t_s);
  bool started() const { return started_; }
  // One tick, on what the feet sense.
  const WalkingOutput &update(const RobotModel &model, const VelocityCommand &cmd, const FootSensing &feet, double t_s);
  // The same with feet that sense exactly (free = not in contact) and no slip evidence.
  const WalkingOutput &update(const RobotModel &model, const VelocityCommand &cmd,
                              const std::array<bool, kNumLegs> &sensed_contact, double t_s) {
    FootSensing feet;
    feet.contact = sensed_contact;
    for (size_t i = 0; i < feet.free.size(); ++i) feet.free[i] = !sensed_contact[i];
    return update(model, cmd, feet, t_s);
  }
  const WalkingCounters &counters() const { return counters_; }
  bool walking(double t_s) const { return gait_.walking(t_s); }
  double yaw_ref_rad() const { return yaw_; }
  LegPhase phase(int leg) const { return legs_[static_cast<size_t>(leg)].phase; }
  const Eigen::Vector2d &com_xy_ref() const { return com_xy_; }

 private:
  struct Leg {
    LegPhase phase = LegPhase::kStance;
    Eigen::Vector3d foothold = Eigen::Vector3d::Zero();  // last stance point
    Eigen::Vector3d liftoff = Eigen::Vector3d::Zero();
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double apex_m = 0.0;  // this swing's apex height, within the drives' speed (swing.h)
    Eigen::Vector3d swing_ref = Eigen::Vector3d::Zero();     // the swing reference sent last tick
    int stumbles = 0;                                        // stumbles in this step
    Eigen::Vector3d stumble_from = Eigen::Vector3d::Zero();  // retraction: from where it was caught
    Eigen::Vector3d stumble_to = Eigen::Vector3d::Zero();    // ... to above and behind it
    Eigen::Vector2d stumble_dir = Eigen::Vector2d::UnitX();  // the step's direction (W, unit)
    double stumble_t0_s = -1.0;                              // retracting since (-1: not), for stumble_retract_s
    double touchdown_t_s = -1e9;
    double planned_end_s = 0.0;  // scheduled end of the swing
    double liftoff_t_s = 0.0;
    double unload_t0_s = -1.0;  // unloading for lift-off since (-1: not unloading)
    bool late_counted = false;
    double slip_until_s = -1e9;
    double slip_since_s = -1.0;  // p_slip above the threshold since (-1: not)
    double free_since_s = -1.0;  // a loaded stance foot sensing itself free since (-1: not)
    bool slipping = false;
    Eigen::Vector2d nominal_b = Eigen::Vector2d::Zero();  // stance point from the footholds' centre, yaw frame
  };
  void integrate_base(const RobotModel &model, const VelocityCommand &cmd, double dt_s);
  void fit_terrain();
  Eigen::Vector2d footholds_centre() const;
  void start_gait_when_centred(const RobotModel &model, const VelocityCommand &cmd, double t_s);
  double terrain_z(const Eigen::Vector2d &xy) const;
  // The other diagonal pair stands, each foot loaded for at least loaded_for_s.
  bool others_stand(int leg, double t_s, double loaded_for_s) const;
  void update_leg(int leg, const RobotModel &model, const FootSensing &feet, double t_s);
  // The swinging (or late) foot at ankle_w is held back from its reference: a stumble.
  bool stumbled(const Leg &l, const Eigen::Vector3d &ankle_w, bool sensed) const;
  Eigen::Vector3d plan_foothold(int leg, const RobotModel &model, double remaining_s) const;
  // The foothold a swing aims at: the plan, or after a stumble at least stumble_reach_m past
  // the point the foot was caught at.
  Eigen::Vector3d swing_target(int leg, const RobotModel &model, double remaining_s) const;
  // A new swing from `from` to the leg's (re-planned) foothold, ending at the earliest after
  // min_swing_fraction of a nominal swing.
  void begin_swing(int leg, const RobotModel &model, const Eigen::Vector3d &from, double t_s, double remaining_s);

  WalkingSettings s_;
  double lambda_min_n_, gravity_;
  TrotGait gait_;
  bool started_ = false;
  double last_t_s_ = 0.0;
  double walk_requested_s_ = -1.0;  // a walk command waits for the CoM over the centre since (-1: none)
  Eigen::Vector2d com_xy_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d stand_offset_b_ = Eigen::Vector2d::Zero();  // CoM from the footholds' centre
  double yaw_ = 0.0, roll_ = 0.0, pitch_ = 0.0;
  double stand_height_m_ = 0.0;                        // CoM above the terrain plane as the stand left it
  double height_m_ = 0.0;                              // CoM height reference above the terrain plane, rate-limited
  Eigen::Vector3d terrain_ = Eigen::Vector3d::Zero();  // z = a x + b y + c
  Eigen::Vector2d v_cmd_w_ = Eigen::Vector2d::Zero();
  double wz_cmd_ = 0.0;
  std::array<Leg, kNumLegs> legs_{};
  WalkingOutput out_;
  WalkingCounters counters_;
};

}  // namespace sf::host
