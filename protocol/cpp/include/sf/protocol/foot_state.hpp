// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// FootState: Foot state at 400 Hz: filtered orientations, calibrated wrench at the ankle centre, contact, validity and faults.
struct FootState {
  static constexpr const char* kName = "FootState";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"FootState_LF", "FootState_RF", "FootState_LH", "FootState_RH"};
  static constexpr uint32_t kType = 0x02;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 48;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 32;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "SampleTime_us", "SoleQuat_W", "SoleQuat_X", "SoleQuat_Y", "SoleQuat_Z", "ShankQuat_W", "ShankQuat_X", "ShankQuat_Y", "ShankQuat_Z", "Force_X", "Force_Y", "Force_Z", "Torque_X", "Torque_Y", "Torque_Z", "Contact", "ContactHint", "OrientationValid", "ShankValid", "WrenchValid", "AccelAccepted", "Saturated_Fxy", "Saturated_Fz", "Saturated_Torque", "Fault_ImuSole", "Fault_ImuShank", "Fault_Adc", "Fault_Config", "Fault_Can", "AdcSamples"};
  static constexpr double kSoleQuatWScale = 3.051850947599719e-05, kSoleQuatWMin = -1.0, kSoleQuatWMax = 1.0;
  static constexpr double kSoleQuatXScale = 3.051850947599719e-05, kSoleQuatXMin = -1.0, kSoleQuatXMax = 1.0;
  static constexpr double kSoleQuatYScale = 3.051850947599719e-05, kSoleQuatYMin = -1.0, kSoleQuatYMax = 1.0;
  static constexpr double kSoleQuatZScale = 3.051850947599719e-05, kSoleQuatZMin = -1.0, kSoleQuatZMax = 1.0;
  static constexpr double kShankQuatWScale = 3.051850947599719e-05, kShankQuatWMin = -1.0, kShankQuatWMax = 1.0;
  static constexpr double kShankQuatXScale = 3.051850947599719e-05, kShankQuatXMin = -1.0, kShankQuatXMax = 1.0;
  static constexpr double kShankQuatYScale = 3.051850947599719e-05, kShankQuatYMin = -1.0, kShankQuatYMax = 1.0;
  static constexpr double kShankQuatZScale = 3.051850947599719e-05, kShankQuatZMin = -1.0, kShankQuatZMax = 1.0;
  static constexpr double kForceXScale = 0.02, kForceXMin = -600.0, kForceXMax = 600.0;
  static constexpr double kForceYScale = 0.02, kForceYMin = -600.0, kForceYMax = 600.0;
  static constexpr double kForceZScale = 0.04, kForceZMin = -1300.0, kForceZMax = 1300.0;
  static constexpr double kTorqueXScale = 0.001, kTorqueXMin = -20.0, kTorqueXMax = 20.0;
  static constexpr double kTorqueYScale = 0.001, kTorqueYMin = -20.0, kTorqueYMax = 20.0;
  static constexpr double kTorqueZScale = 0.001, kTorqueZMin = -20.0, kTorqueZMax = 20.0;
  uint32_t sample_time_us{};  // us
  double sole_quat_w{};
  double sole_quat_x{};
  double sole_quat_y{};
  double sole_quat_z{};
  double shank_quat_w{};
  double shank_quat_x{};
  double shank_quat_y{};
  double shank_quat_z{};
  double force_x{};  // N
  double force_y{};  // N
  double force_z{};  // N
  double torque_x{};  // Nm
  double torque_y{};  // Nm
  double torque_z{};  // Nm
  Contact contact{};
  Hint contact_hint{};
  bool orientation_valid{};
  bool shank_valid{};
  bool wrench_valid{};
  bool accel_accepted{};
  bool saturated_fxy{};
  bool saturated_fz{};
  bool saturated_torque{};
  bool fault_imu_sole{};
  bool fault_imu_shank{};
  bool fault_adc{};
  bool fault_config{};
  bool fault_can{};
  uint8_t adc_samples{};

  // From the physical values of sf_frame_decode() (DBC order).
  static FootState from_values(const double* v) {
    FootState m;
    m.sample_time_us = detail::to_uint<uint32_t>(v[2]);
    m.sole_quat_w = v[3];
    m.sole_quat_x = v[4];
    m.sole_quat_y = v[5];
    m.sole_quat_z = v[6];
    m.shank_quat_w = v[7];
    m.shank_quat_x = v[8];
    m.shank_quat_y = v[9];
    m.shank_quat_z = v[10];
    m.force_x = v[11];
    m.force_y = v[12];
    m.force_z = v[13];
    m.torque_x = v[14];
    m.torque_y = v[15];
    m.torque_z = v[16];
    m.contact = static_cast<Contact>(static_cast<int>(v[17]));
    m.contact_hint = static_cast<Hint>(static_cast<int>(v[18]));
    m.orientation_valid = v[19] != 0.0;
    m.shank_valid = v[20] != 0.0;
    m.wrench_valid = v[21] != 0.0;
    m.accel_accepted = v[22] != 0.0;
    m.saturated_fxy = v[23] != 0.0;
    m.saturated_fz = v[24] != 0.0;
    m.saturated_torque = v[25] != 0.0;
    m.fault_imu_sole = v[26] != 0.0;
    m.fault_imu_shank = v[27] != 0.0;
    m.fault_adc = v[28] != 0.0;
    m.fault_config = v[29] != 0.0;
    m.fault_can = v[30] != 0.0;
    m.adc_samples = detail::to_uint<uint8_t>(v[31]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(sample_time_us);
    v[3] = sole_quat_w;
    v[4] = sole_quat_x;
    v[5] = sole_quat_y;
    v[6] = sole_quat_z;
    v[7] = shank_quat_w;
    v[8] = shank_quat_x;
    v[9] = shank_quat_y;
    v[10] = shank_quat_z;
    v[11] = force_x;
    v[12] = force_y;
    v[13] = force_z;
    v[14] = torque_x;
    v[15] = torque_y;
    v[16] = torque_z;
    v[17] = static_cast<double>(contact);
    v[18] = static_cast<double>(contact_hint);
    v[19] = orientation_valid ? 1.0 : 0.0;
    v[20] = shank_valid ? 1.0 : 0.0;
    v[21] = wrench_valid ? 1.0 : 0.0;
    v[22] = accel_accepted ? 1.0 : 0.0;
    v[23] = saturated_fxy ? 1.0 : 0.0;
    v[24] = saturated_fz ? 1.0 : 0.0;
    v[25] = saturated_torque ? 1.0 : 0.0;
    v[26] = fault_imu_sole ? 1.0 : 0.0;
    v[27] = fault_imu_shank ? 1.0 : 0.0;
    v[28] = fault_adc ? 1.0 : 0.0;
    v[29] = fault_config ? 1.0 : 0.0;
    v[30] = fault_can ? 1.0 : 0.0;
    v[31] = static_cast<double>(adc_samples);
  }
};

}  // namespace sf::proto
