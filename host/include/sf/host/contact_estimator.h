// Contact and slip state of one leg: a hidden Markov model over {swing, stance, slip} (slip a
// stance whose contact point moves), in the spirit of Jenelten, Hwangbo, Tresoldi, Bellicoso,
// Hutter, "Dynamic locomotion on slippery ground", RA-L 4(4), 2019: contact is not observed,
// it is inferred each tick by fusing what the sensors say, weighted by how much each can be
// trusted, with a prior that carries the previous belief forward (forward algorithm, one
// step per tick).
//
// Evidence, each an independent likelihood per state (a missing one is left out):
//  - the force along the sole normal: measured by the sensorized foot (FootState), or in the
//    kinematics/dynamics-only variant the normal component of the force the joint torques
//    imply, (J_leg^T)^-1 (h_leg - tau_leg); a logistic step at force_threshold_n;
//  - the foot's own contact flag (firmware hysteresis) - sensorized variant only;
//  - the expected contact (the standing controller, later the gait schedule);
//  - the foot's height over the height where it last stood (leg kinematics + base estimate);
//  - the foot's velocity in W (leg kinematics + base estimate): near zero in stance, not in
//    slip; in swing it is uninformative.
// Output: p_contact = P(stance) + P(slip), p_slip = P(slip), and the most likely state.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

namespace sf::host {

enum class LegContactState : uint8_t { kSwing = 0, kStance = 1, kSlip = 2 };
const char *leg_contact_state_name(LegContactState s);

enum class ContactVariant : uint8_t { kFootSensor, kKinematicsOnly };
const char *contact_variant_name(ContactVariant v);

struct ContactEstimatorSettings {
  // Per-tick transition probabilities (400 Hz).
  double p_touchdown = 0.02;                                      // swing -> stance
  double p_liftoff = 0.01;                                        // stance -> swing
  double p_slip_onset = 0.005;                                    // stance -> slip
  double p_slip_end = 0.1;                                        // slip -> stance
  double p_slip_liftoff = 0.02;                                   // slip -> swing
  double force_threshold_n = 20.0, force_scale_n = 6.0;           // logistic step, foot sensor
  double dyn_force_threshold_n = 30.0, dyn_force_scale_n = 12.0;  // from joint torques
  double flag_trust = 0.9;                                        // P(flag says stance | stance)
  double expected_trust = 0.7;                                    // P(expected stance | stance)
  double height_sd_m = 0.01;                                      // stance: foot height over its last stance height
  double height_swing_range_m = 0.2;
  double stance_speed_sd_mps = 0.02;  // foot speed in W while standing still
  double slip_speed_mps = 0.06;       // typical speed of a slipping foot
  double swing_speed_sd_mps = 0.5;
  double kinematic_outlier_ratio = 0.02;  // floor of a kinematic likelihood, x the swing one
  double min_probability = 1e-6;          // floor: no state is ever ruled out for good
};

struct ContactEvidence {
  bool force_valid = false;
  double force_normal_n = 0.0;
  bool flag_valid = false;
  bool flag_stance = false;
  bool expected_valid = false;
  bool expected_stance = false;
  bool foot_valid = false;  // foot position and velocity in W known
  Eigen::Vector3d foot_pos_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d foot_vel_w = Eigen::Vector3d::Zero();
};

struct LegContact {
  double p_contact = 0.0, p_slip = 0.0;
  LegContactState state = LegContactState::kSwing;
};

class LegContactEstimator {
 public:
  explicit LegContactEstimator(ContactVariant variant = ContactVariant::kFootSensor,
                               const ContactEstimatorSettings &s = ContactEstimatorSettings());
  const LegContact &update(const ContactEvidence &e);
  const LegContact &output() const { return out_; }
  ContactVariant variant() const { return variant_; }
  void reset();

 private:
  ContactVariant variant_;
  ContactEstimatorSettings s_;
  std::array<double, 3> belief_{};  // swing, stance, slip
  bool stance_height_known_ = false;
  double stance_height_m_ = 0.0;
  LegContact out_;
};

// The velocity a foot's slip is judged on (ContactEvidence::foot_vel_w): the foot's own in W
// (leg kinematics on the base estimate) or its velocity against any other stance foot,
// whichever is smaller. An error of the base velocity moves every foot alike, and a foot still
// counted in contact while it lifts or settles moves alone: against the mean of the other
// stance feet either read as a slip of a standing foot (per-tick precision against the bench's
// truth, seed 1: flat trot 0.05, V planks 0.21; this way 0.10 and 0.50, recall 0.83-0.86
// either way). A slide of the whole stance at once is not seen this way; it shows as base
// motion.
template <std::size_t N>
Eigen::Vector3d velocity_against_ground(std::size_t foot, const std::array<Eigen::Vector3d, N> &foot_vel_w,
                                        const std::array<bool, N> &stance) {
  Eigen::Vector3d v = foot_vel_w[foot];
  for (std::size_t other = 0; other < N; ++other) {
    if (other == foot || !stance[other]) continue;
    const Eigen::Vector3d against = foot_vel_w[foot] - foot_vel_w[other];
    if (against.squaredNorm() < v.squaredNorm()) v = against;
  }
  return v;
}

}  // namespace sf::host
