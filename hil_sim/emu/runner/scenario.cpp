#include "scenario.hpp"

#include <cmath>
#include <stdexcept>

namespace sf::emu::runner {

namespace {
constexpr double kG = 9.80665;
constexpr double kDeg = M_PI / 180.0;
}  // namespace

Scenario::Scenario(const ScenarioParams &params) : p_(params) {
  if (p_.kind != "static" && p_.kind != "tilt_ramp" && p_.kind != "gait" && p_.kind != "impacts") {
    throw std::invalid_argument("unknown scenario '" + p_.kind + "' (static, tilt_ramp, gait, impacts)");
  }
  if (p_.ramp_s <= 0 || p_.gait_period_s <= 0 || p_.duty <= 0 || p_.duty >= 1 || p_.impact_s <= 0 ||
      p_.impact_period_s <= 0) {
    throw std::invalid_argument("scenario times must be > 0 and duty within (0, 1)");
  }
}

Scenario::Pose Scenario::pose(double t, double phase) const {
  Pose q{p_.roll_deg * kDeg, p_.pitch_deg * kDeg, 0, 0, 0, p_.load_n, 0};
  if (p_.kind == "tilt_ramp") {
    const double s = std::min(t / p_.ramp_s, 1.0);
    q.roll *= s;
    q.pitch *= s;
    if (t < p_.ramp_s) {
      q.roll_rate = p_.roll_deg * kDeg / p_.ramp_s;
      q.pitch_rate = p_.pitch_deg * kDeg / p_.ramp_s;
    }
  } else if (p_.kind == "gait") {
    const double T = p_.gait_period_s, stance = p_.duty * T;
    const double c = std::fmod(t + phase + 10.0 * T, T);  // time in the cycle
    if (c >= stance) {  // swing: the foot pitches forward and back, lifted and set down
      const double u = (c - stance) / (T - stance), w = 2.0 * M_PI / (T - stance);
      const double amp = p_.swing_pitch_deg * kDeg;
      q.pitch += amp * std::sin(M_PI * u) * std::sin(M_PI * u);
      q.pitch_rate = amp * M_PI / (T - stance) * std::sin(2.0 * M_PI * u);
      q.vertical_accel = 0.05 * w * w * std::cos(w * (c - stance));  // 5 cm lift, harmonic
      q.load = 0.0;
    } else {
      // Load rises and falls smoothly over the stance; touchdown impact decays.
      q.load = p_.load_n * std::sin(M_PI * c / stance) * 0.5 + p_.load_n * 0.5;
      const double decay = std::exp(-c / p_.impact_s);
      q.load += p_.impact_n * decay;
      q.spike_g = p_.impact_g * decay;
    }
  } else if (p_.kind == "impacts") {
    const double c = std::fmod(t + phase, p_.impact_period_s);
    const double decay = std::exp(-c / p_.impact_s);
    q.load += p_.impact_n * decay;
    q.spike_g = p_.impact_g * decay;
  }
  return q;
}

int Scenario::contact(double t, double phase) const {
  if (p_.kind != "gait") return 1;
  const double c = std::fmod(t + phase + 10.0 * p_.gait_period_s, p_.gait_period_s);
  return c < p_.duty * p_.gait_period_s ? 1 : 0;
}

SensorTruth Scenario::truth(double t, double phase) const {
  const Pose q = pose(t, phase);
  const double cr = std::cos(q.roll), sr = std::sin(q.roll), cp = std::cos(q.pitch), sp = std::sin(q.pitch);
  // World vertical (up) in the foot frame: R^T e_z with R = Ry(pitch) Rx(roll).
  const double up[3] = {-sp, sr * cp, cr * cp};
  SensorTruth truth;
  const double f = kG + q.vertical_accel + q.spike_g * kG;  // specific force along world up
  // Body rates of roll then pitch (ZYX, yaw 0): w = [roll', pitch' cos(roll), -pitch' sin(roll)]
  const std::array<double, 3> rate{q.roll_rate, q.pitch_rate * cr, -q.pitch_rate * sr};
  for (int i = 0; i < 3; ++i) {
    truth.sole.specific_force_mps2[i] = f * up[i];
    truth.shank.specific_force_mps2[i] = f * up[i];
  }
  truth.sole.angular_rate_radps = rate;
  truth.shank.angular_rate_radps = rate;
  truth.sole.temperature_c = truth.shank.temperature_c = p_.temperature_c;
  // Ground reaction along world up, seen in the foot frame, and the scripted ankle moment
  // (scaled with the load so that swing is unloaded).
  for (int i = 0; i < 3; ++i) truth.wrench[i] = q.load * up[i];
  const double share = p_.load_n > 0 ? q.load / p_.load_n : 1.0;
  truth.wrench[3] = p_.torque_x_nm * share;
  truth.wrench[4] = p_.torque_y_nm * share;
  truth.wrench[5] = p_.torque_z_nm * share;
  return truth;
}

}  // namespace sf::emu::runner
