// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// RawImu: Raw IMU samples of both MPU-9250s (diagnostics, on request up to 1 kHz).
struct RawImu {
  static constexpr const char* kName = "RawImu";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"RawImu_LF", "RawImu_RF", "RawImu_LH", "RawImu_RH"};
  static constexpr uint32_t kType = 0x04;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 48;
  static constexpr int kRateHz = 1000;
  static constexpr int kSignals = 17;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "SampleTime_us", "SoleAccel_X", "SoleAccel_Y", "SoleAccel_Z", "ShankAccel_X", "ShankAccel_Y", "ShankAccel_Z", "SoleGyro_X", "SoleGyro_Y", "SoleGyro_Z", "ShankGyro_X", "ShankGyro_Y", "ShankGyro_Z", "SoleTemp", "ShankTemp"};
  static constexpr double kSoleAccelXScale = 0.0047884033203125, kSoleAccelXMin = -156.9064, kSoleAccelXMax = 156.9016115966797;
  static constexpr double kSoleAccelYScale = 0.0047884033203125, kSoleAccelYMin = -156.9064, kSoleAccelYMax = 156.9016115966797;
  static constexpr double kSoleAccelZScale = 0.0047884033203125, kSoleAccelZMin = -156.9064, kSoleAccelZMax = 156.9016115966797;
  static constexpr double kShankAccelXScale = 0.0047884033203125, kShankAccelXMin = -156.9064, kShankAccelXMax = 156.9016115966797;
  static constexpr double kShankAccelYScale = 0.0047884033203125, kShankAccelYMin = -156.9064, kShankAccelYMax = 156.9016115966797;
  static constexpr double kShankAccelZScale = 0.0047884033203125, kShankAccelZMin = -156.9064, kShankAccelZMax = 156.9016115966797;
  static constexpr double kSoleGyroXScale = 0.0010642251536550791, kSoleGyroXMin = -34.87252983496963, kSoleGyroXMax = 34.87146560981598;
  static constexpr double kSoleGyroYScale = 0.0010642251536550791, kSoleGyroYMin = -34.87252983496963, kSoleGyroYMax = 34.87146560981598;
  static constexpr double kSoleGyroZScale = 0.0010642251536550791, kSoleGyroZMin = -34.87252983496963, kSoleGyroZMax = 34.87146560981598;
  static constexpr double kShankGyroXScale = 0.0010642251536550791, kShankGyroXMin = -34.87252983496963, kShankGyroXMax = 34.87146560981598;
  static constexpr double kShankGyroYScale = 0.0010642251536550791, kShankGyroYMin = -34.87252983496963, kShankGyroYMax = 34.87146560981598;
  static constexpr double kShankGyroZScale = 0.0010642251536550791, kShankGyroZMin = -34.87252983496963, kShankGyroZMax = 34.87146560981598;
  static constexpr double kSoleTempScale = 0.01, kSoleTempMin = -100.0, kSoleTempMax = 150.0;
  static constexpr double kShankTempScale = 0.01, kShankTempMin = -100.0, kShankTempMax = 150.0;
  uint32_t sample_time_us{};  // us
  double sole_accel_x{};  // m/s^2
  double sole_accel_y{};  // m/s^2
  double sole_accel_z{};  // m/s^2
  double shank_accel_x{};  // m/s^2
  double shank_accel_y{};  // m/s^2
  double shank_accel_z{};  // m/s^2
  double sole_gyro_x{};  // rad/s
  double sole_gyro_y{};  // rad/s
  double sole_gyro_z{};  // rad/s
  double shank_gyro_x{};  // rad/s
  double shank_gyro_y{};  // rad/s
  double shank_gyro_z{};  // rad/s
  double sole_temp{};  // degC
  double shank_temp{};  // degC

  // From the physical values of sf_frame_decode() (DBC order).
  static RawImu from_values(const double* v) {
    RawImu m;
    m.sample_time_us = detail::to_uint<uint32_t>(v[2]);
    m.sole_accel_x = v[3];
    m.sole_accel_y = v[4];
    m.sole_accel_z = v[5];
    m.shank_accel_x = v[6];
    m.shank_accel_y = v[7];
    m.shank_accel_z = v[8];
    m.sole_gyro_x = v[9];
    m.sole_gyro_y = v[10];
    m.sole_gyro_z = v[11];
    m.shank_gyro_x = v[12];
    m.shank_gyro_y = v[13];
    m.shank_gyro_z = v[14];
    m.sole_temp = v[15];
    m.shank_temp = v[16];
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(sample_time_us);
    v[3] = sole_accel_x;
    v[4] = sole_accel_y;
    v[5] = sole_accel_z;
    v[6] = shank_accel_x;
    v[7] = shank_accel_y;
    v[8] = shank_accel_z;
    v[9] = sole_gyro_x;
    v[10] = sole_gyro_y;
    v[11] = sole_gyro_z;
    v[12] = shank_gyro_x;
    v[13] = shank_gyro_y;
    v[14] = shank_gyro_z;
    v[15] = sole_temp;
    v[16] = shank_temp;
  }
};

}  // namespace sf::proto
