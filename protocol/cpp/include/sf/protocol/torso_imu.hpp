// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// TorsoImu: Torso IMU at the URDF imu_link: angular rate and specific force, one sample per 400 Hz tick.
struct TorsoImu {
  static constexpr const char* kName = "TorsoImu";
  static constexpr uint32_t kId = 0x232;
  static constexpr int kBytes = 32;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 12;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Tick", "AngRate_X", "AngRate_Y", "AngRate_Z", "SpecForce_X", "SpecForce_Y", "SpecForce_Z", "Saturated_Gyro", "Saturated_Accel", "DeviceError"};
  static constexpr double kAngRateXScale = 1e-06, kAngRateXMin = -20.0, kAngRateXMax = 20.0;
  static constexpr double kAngRateYScale = 1e-06, kAngRateYMin = -20.0, kAngRateYMax = 20.0;
  static constexpr double kAngRateZScale = 1e-06, kAngRateZMin = -20.0, kAngRateZMax = 20.0;
  static constexpr double kSpecForceXScale = 1e-05, kSpecForceXMin = -400.0, kSpecForceXMax = 400.0;
  static constexpr double kSpecForceYScale = 1e-05, kSpecForceYMin = -400.0, kSpecForceYMax = 400.0;
  static constexpr double kSpecForceZScale = 1e-05, kSpecForceZMin = -400.0, kSpecForceZMax = 400.0;
  uint32_t tick{};
  double ang_rate_x{};  // rad/s
  double ang_rate_y{};  // rad/s
  double ang_rate_z{};  // rad/s
  double spec_force_x{};  // m/s^2
  double spec_force_y{};  // m/s^2
  double spec_force_z{};  // m/s^2
  bool saturated_gyro{};
  bool saturated_accel{};
  bool device_error{};

  // From the physical values of sf_frame_decode() (DBC order).
  static TorsoImu from_values(const double* v) {
    TorsoImu m;
    m.tick = detail::to_uint<uint32_t>(v[2]);
    m.ang_rate_x = v[3];
    m.ang_rate_y = v[4];
    m.ang_rate_z = v[5];
    m.spec_force_x = v[6];
    m.spec_force_y = v[7];
    m.spec_force_z = v[8];
    m.saturated_gyro = v[9] != 0.0;
    m.saturated_accel = v[10] != 0.0;
    m.device_error = v[11] != 0.0;
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(tick);
    v[3] = ang_rate_x;
    v[4] = ang_rate_y;
    v[5] = ang_rate_z;
    v[6] = spec_force_x;
    v[7] = spec_force_y;
    v[8] = spec_force_z;
    v[9] = saturated_gyro ? 1.0 : 0.0;
    v[10] = saturated_accel ? 1.0 : 0.0;
    v[11] = device_error ? 1.0 : 0.0;
  }
};

}  // namespace sf::proto
