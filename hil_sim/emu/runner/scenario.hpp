// Scripted motion for the standalone runner: what the sole IMU, shank IMU and ankle
// wrench sensor of one foot experience over time. The foot frame F is rotated from the world
// by roll (about x) then pitch (about y), yaw 0: R = Ry(pitch) Rx(roll) (ZYX with yaw 0).
// The shank is rigid with the foot here (the ankle is not modelled by the runner).
#pragma once

#include <string>

#include "sf/emu/foot_mcu.hpp"

namespace sf::emu::runner {

struct ScenarioParams {
  std::string kind = "static";              // static | tilt_ramp | gait | impacts
  double roll_deg = 0.0, pitch_deg = 0.0;   // static tilt, or the end of the ramp
  double ramp_s = 2.0;                      // tilt_ramp: time to reach roll/pitch
  double load_n = 200.0;                    // normal force in stance (static: always)
  double gait_period_s = 0.8, duty = 0.6;   // gait: stance fraction of the cycle
  double swing_pitch_deg = 20.0;            // gait: pitch swing amplitude in swing
  double impact_n = 400.0, impact_g = 4.0;  // extra force / acceleration at touchdown
  double impact_s = 0.02;                   // impact decay time constant
  double impact_period_s = 0.5;             // impacts: one every period
  double temperature_c = 25.0;
  double torque_x_nm = 0.0, torque_y_nm = 0.0, torque_z_nm = 0.0;  // in the foot frame, in stance
};

class Scenario {
 public:
  explicit Scenario(const ScenarioParams &params);
  // Truth at time t (seconds); phase_s shifts the gait cycle (one per foot).
  SensorTruth truth(double t_s, double phase_s = 0.0) const;
  // 0 swing, 1 stance (the gait's ground truth; static and ramp: stance).
  int contact(double t_s, double phase_s = 0.0) const;
  double gait_period_s() const { return p_.gait_period_s; }

 private:
  struct Pose {
    double roll, pitch, roll_rate, pitch_rate, vertical_accel, load, spike_g;
  };
  Pose pose(double t_s, double phase_s) const;
  ScenarioParams p_;
};

}  // namespace sf::emu::runner
