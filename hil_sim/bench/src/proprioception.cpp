#include "proprioception.hpp"

#include <algorithm>
#include <cmath>

namespace sf::bench {
namespace {

ImuAxisParams axis_params(const sf::world::World &w, const char *part, const char *unit_nd, const char *unit) {
  const std::string p = std::string("torso_imu_") + part + "_";
  ImuAxisParams a;
  a.noise_density = w.model_numeric(p + "noise_density_" + unit_nd);
  a.turn_on_bias_sd = w.model_numeric(p + "turn_on_bias_sd_" + unit);
  a.bias_random_walk = w.model_numeric(p + "bias_random_walk_" + unit + "_per_sqrts");
  a.full_scale = w.model_numeric(p + "full_scale_" + unit);
  a.lsb = w.model_numeric(p + "lsb_" + unit);
  return a;
}

double quantise(double v, double lsb) { return lsb > 0.0 ? lsb * std::nearbyint(v / lsb) : v; }

}  // namespace

TorsoImu::TorsoImu(const sf::world::World &world, uint64_t seed)
    : gyro_(axis_params(world, "gyro", "radps_per_sqrthz", "radps")),
      accel_(axis_params(world, "accel", "mps2_per_sqrthz", "mps2")),
      noise_(seed * 7 + 3) {
  for (int i = 0; i < 3; ++i) {
    bias_gyro_[i] = noise_() * gyro_.turn_on_bias_sd;
    bias_accel_[i] = noise_() * accel_.turn_on_bias_sd;
  }
}

double TorsoImu::measure(double truth, double &bias, const ImuAxisParams &p, double step_s, bool &saturated) {
  bias += noise_() * p.bias_random_walk * std::sqrt(step_s);
  const double v = truth + bias;
  if (std::fabs(v) >= p.full_scale) saturated = true;
  return std::clamp(v, -p.full_scale, p.full_scale);
}

void TorsoImu::sample(const sf::world::World &world) {
  const sf::world::ImuTruth t = world.torso_imu();
  const double step_s = static_cast<double>(world.timestep_ns()) * 1e-9;
  for (int i = 0; i < 3; ++i) {
    sum_gyro_[i] += measure(t.angular_rate_radps[i], bias_gyro_[i], gyro_, step_s, sat_gyro_);
    sum_accel_[i] += measure(t.specific_force_mps2[i], bias_accel_[i], accel_, step_s, sat_accel_);
  }
  ++samples_;
}

TorsoImuSample TorsoImu::output(const sf::world::World &world, double tick_s) {
  if (samples_ == 0) sample(world);  // the first tick: the reading at rest before any step
  TorsoImuSample s;
  const double rate_sqrt = std::sqrt(1.0 / tick_s);
  for (int i = 0; i < 3; ++i) {
    const double g = sum_gyro_[i] / samples_ + noise_() * gyro_.noise_density * rate_sqrt;
    const double a = sum_accel_[i] / samples_ + noise_() * accel_.noise_density * rate_sqrt;
    s.angular_rate_radps[i] = quantise(std::clamp(g, -gyro_.full_scale, gyro_.full_scale), gyro_.lsb);
    s.specific_force_mps2[i] = quantise(std::clamp(a, -accel_.full_scale, accel_.full_scale), accel_.lsb);
  }
  s.saturated_gyro = sat_gyro_;
  s.saturated_accel = sat_accel_;
  sum_gyro_ = {};
  sum_accel_ = {};
  samples_ = 0;
  sat_gyro_ = sat_accel_ = false;
  return s;
}

JointEncoders::JointEncoders(const sf::world::World &world, uint64_t seed)
    : lsb_rad_(world.model_numeric("joint_encoders_position_lsb_rad")),
      noise_sd_rad_(world.model_numeric("joint_encoders_position_noise_sd_rad")),
      filter_hz_(world.model_numeric("joint_encoders_velocity_filter_hz")),
      differentiated_(world.model_numeric("joint_encoders_velocity_source") != 0.0),
      noise_(seed * 11 + 5) {}

void JointEncoders::sample(const sf::world::World &world) {
  const sf::world::JointTruth t = world.joints();
  const double dt = static_cast<double>(world.timestep_ns()) * 1e-9;
  const double alpha = filter_hz_ > 0.0 ? 1.0 - std::exp(-2.0 * 3.14159265358979323846 * filter_hz_ * dt) : 1.0;
  for (int k = 0; k < sf::world::kJoints; ++k) {
    const double q = quantise(t.position_rad[k] + noise_() * noise_sd_rad_, lsb_rad_);
    if (primed_) {
      velocity_[k] += alpha * ((q - position_[k]) / dt - velocity_[k]);
    } else {
      velocity_[k] = t.velocity_radps[k];
    }
    position_[k] = q;
  }
  primed_ = true;
}

sf::world::JointTruth JointEncoders::read(const sf::world::JointTruth &truth) const {
  sf::world::JointTruth j = truth;
  if (!primed_) return j;
  j.position_rad = position_;
  if (differentiated_) j.velocity_radps = velocity_;
  return j;
}

}  // namespace sf::bench
