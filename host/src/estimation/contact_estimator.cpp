#include "sf/host/contact_estimator.h"

#include <algorithm>
#include <cmath>

namespace sf::host {
namespace {

constexpr int kSw = 0, kSt = 1, kSl = 2;

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }
double gauss(double x, double sd) { return std::exp(-0.5 * x * x / (sd * sd)) / sd; }

}  // namespace

const char *leg_contact_state_name(LegContactState s) {
  switch (s) {
    case LegContactState::kSwing: return "swing";
    case LegContactState::kStance: return "stance";
    case LegContactState::kSlip: return "slip";
  }
  return "?";
}

const char *contact_variant_name(ContactVariant v) {
  return v == ContactVariant::kFootSensor ? "foot_sensor" : "kinematics_only";
}

LegContactEstimator::LegContactEstimator(ContactVariant variant, const ContactEstimatorSettings &s)
    : variant_(variant), s_(s) {
  reset();
}

void LegContactEstimator::reset() {
  belief_ = {0.5, 0.5, 0.0};
  stance_height_known_ = false;
  out_ = LegContact{};
}

const LegContact &LegContactEstimator::update(const ContactEvidence &e) {
  // Predict: the Markov chain one tick on.
  const std::array<double, 3> &b = belief_;
  std::array<double, 3> prior{
      b[kSw] * (1.0 - s_.p_touchdown) + b[kSt] * s_.p_liftoff + b[kSl] * s_.p_slip_liftoff,
      b[kSw] * s_.p_touchdown + b[kSt] * (1.0 - s_.p_liftoff - s_.p_slip_onset) + b[kSl] * s_.p_slip_end,
      b[kSt] * s_.p_slip_onset + b[kSl] * (1.0 - s_.p_slip_end - s_.p_slip_liftoff)};
  // Likelihoods of the evidence under swing / stance / slip.
  std::array<double, 3> lik{1.0, 1.0, 1.0};
  if (e.force_valid) {
    const bool sensor = variant_ == ContactVariant::kFootSensor;
    const double f0 = sensor ? s_.force_threshold_n : s_.dyn_force_threshold_n;
    const double fs = sensor ? s_.force_scale_n : s_.dyn_force_scale_n;
    const double p_loaded = logistic((e.force_normal_n - f0) / fs);
    lik[kSw] *= 1.0 - p_loaded;
    lik[kSt] *= p_loaded;
    lik[kSl] *= p_loaded;
  }
  if (e.flag_valid && variant_ == ContactVariant::kFootSensor) {
    const double p = e.flag_stance ? s_.flag_trust : 1.0 - s_.flag_trust;
    lik[kSw] *= 1.0 - p;
    lik[kSt] *= p;
    lik[kSl] *= p;
  }
  if (e.expected_valid) {
    const double p = e.expected_stance ? s_.expected_trust : 1.0 - s_.expected_trust;
    lik[kSw] *= 1.0 - p;
    lik[kSt] *= p;
    lik[kSl] *= p;
  }
  if (e.foot_valid) {
    // The kinematic evidence rests on the base estimate, which can be wrong for a while (an
    // IMU gap, a slide of the whole stance): each likelihood has a floor (an outlier model),
    // so it can outvote a weak prior but never the force the foot measures.
    const double floor_ratio = s_.kinematic_outlier_ratio;
    if (stance_height_known_) {
      const double dh = e.foot_pos_w.z() - stance_height_m_;
      const double l_sw = 1.0 / s_.height_swing_range_m;
      const double l_st = gauss(dh, s_.height_sd_m) + floor_ratio * l_sw;
      lik[kSw] *= l_sw;
      lik[kSt] *= l_st;
      lik[kSl] *= l_st;
    }
    const double speed = e.foot_vel_w.norm();
    // stance: speed near zero; slip: a ramp up to slip_speed, flat beyond; swing: broad.
    const double l_sw = gauss(speed, s_.swing_speed_sd_mps);
    lik[kSt] *= gauss(speed, s_.stance_speed_sd_mps) + floor_ratio * l_sw;
    lik[kSl] *= std::min(speed / s_.slip_speed_mps, 1.0) / s_.slip_speed_mps + floor_ratio * l_sw;
    lik[kSw] *= l_sw;
  }
  double sum = 0.0;
  for (int k = 0; k < 3; ++k)
    sum += belief_[static_cast<size_t>(k)] = prior[static_cast<size_t>(k)] * lik[static_cast<size_t>(k)];
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    belief_ = prior;  // contradicting evidence (or none usable): keep the prediction
    sum = prior[0] + prior[1] + prior[2];
  }
  double floor_sum = 0.0;
  for (double &p : belief_) {
    p = std::max(p / sum, s_.min_probability);
    floor_sum += p;
  }
  for (double &p : belief_) p /= floor_sum;
  out_.p_contact = belief_[kSt] + belief_[kSl];
  out_.p_slip = belief_[kSl];
  const int best = static_cast<int>(std::max_element(belief_.begin(), belief_.end()) - belief_.begin());
  out_.state = static_cast<LegContactState>(best);
  if (out_.state == LegContactState::kStance && e.foot_valid) {
    // Where the foot stands now: the reference of the height evidence.
    stance_height_m_ = e.foot_pos_w.z();
    stance_height_known_ = true;
  }
  return out_;
}

}  // namespace sf::host
