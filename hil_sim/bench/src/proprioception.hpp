// The robot's own sensors as the bench models them (parameters: hil_sim/world/robot/
// anymal_sf.yaml, carried into the model file as <numeric> fields by build_mjcf.py).
//
// TorsoImu: a MEMS IMU at the URDF imu_link. Every physics step it reads MuJoCo's ideal
// specific force and angular rate, adds its bias (turn-on bias drawn from the seed plus a
// random walk), clamps each axis at the full scale (flagging saturation); once per control
// tick it outputs the mean of the tick's samples plus white noise of the datasheet's noise
// density (sd = density * sqrt(output rate)), quantised to the converter's LSB.
//
// JointEncoders: the drive's absolute encoder (quantised position plus noise) and the drive's
// velocity: the finite difference of successive readings at the physics rate through a
// first-order low-pass, or MuJoCo's velocity (velocity_source truth).
#pragma once

#include <array>
#include <cstdint>

#include "gaussian.hpp"
#include "sf/world/world.hpp"

namespace sf::bench {

struct ImuAxisParams {
  double noise_density = 0.0;  // per sqrt(Hz)
  double turn_on_bias_sd = 0.0;
  double bias_random_walk = 0.0;  // per sqrt(s)
  double full_scale = 0.0;
  double lsb = 0.0;
};

struct TorsoImuSample {
  sf::world::Vec3 angular_rate_radps{}, specific_force_mps2{};
  bool saturated_gyro = false, saturated_accel = false;
};

class TorsoImu {
 public:
  // Reads the parameters from the world's model; throws WorldError if one is missing.
  TorsoImu(const sf::world::World &world, uint64_t seed);
  // After each physics step.
  void sample(const sf::world::World &world);
  // Once per control tick: the tick's output (the instantaneous reading before any step).
  TorsoImuSample output(const sf::world::World &world, double tick_s);
  const sf::world::Vec3 &gyro_bias() const { return bias_gyro_; }
  const sf::world::Vec3 &accel_bias() const { return bias_accel_; }

 private:
  double measure(double truth, double &bias, const ImuAxisParams &p, double step_s, bool &saturated);

  ImuAxisParams gyro_, accel_;
  SeededGaussian noise_;
  sf::world::Vec3 bias_gyro_{}, bias_accel_{};
  sf::world::Vec3 sum_gyro_{}, sum_accel_{};
  int samples_ = 0;
  bool sat_gyro_ = false, sat_accel_ = false;
};

class JointEncoders {
 public:
  JointEncoders(const sf::world::World &world, uint64_t seed);
  // After each physics step (the drive's sampling).
  void sample(const sf::world::World &world);
  // Position and velocity as the drives report them now; torque is passed through.
  sf::world::JointTruth read(const sf::world::JointTruth &truth) const;

 private:
  double lsb_rad_ = 0.0, noise_sd_rad_ = 0.0, filter_hz_ = 0.0;
  bool differentiated_ = true;
  SeededGaussian noise_;
  sf::world::JointArray position_{}, velocity_{};
  bool primed_ = false;
};

}  // namespace sf::bench
