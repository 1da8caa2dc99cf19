// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
// The protocol for C++ (host, bench): constants, enums, and one typed message per type.
// A message converts to and from the DBC-order value array of sf_frame_decode() and
// sf_frame_encode() (sf/frame.h), which do the E2E, range and rounding work.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <tuple>

#include "sf/can_frame.hpp"

namespace sf::proto {

inline constexpr uint32_t kNodeBits = 4;
inline constexpr uint32_t kNodeMask = 0xF;
// CAN ID = (type << kNodeBits) | node.
constexpr uint32_t can_id(uint32_t type, uint32_t node) { return (type << kNodeBits) | node; }
constexpr uint32_t id_type(uint32_t id) { return id >> kNodeBits; }
constexpr uint32_t id_node(uint32_t id) { return id & kNodeMask; }

namespace detail {
// A decoded physical value as an unsigned integer, saturated: a 64-bit signal's all-ones
// raw value decodes to exactly 2^64, which a plain cast cannot hold (undefined behaviour).
template <typename T>
constexpr T to_uint(double v) {
  constexpr double kLimit = static_cast<double>(std::numeric_limits<T>::max()) + 1.0;  // 2^bits
  if (!(v > 0.0)) return T{0};
  return v >= kLimit ? std::numeric_limits<T>::max() : static_cast<T>(v);
}
}  // namespace detail

inline constexpr uint32_t kNodeHost = 0;
inline constexpr uint32_t kNodeLf = 1;
inline constexpr uint32_t kNodeRf = 2;
inline constexpr uint32_t kNodeLh = 3;
inline constexpr uint32_t kNodeRh = 4;
inline constexpr uint32_t kNodeAll = 15;
inline constexpr int kNumFeet = 4;
// The feet's names in leg order.
inline constexpr std::array<const char*, kNumFeet> kFeetNames = {"LF", "RF", "LH", "RH"};
// A foot's node from its leg index (leg order LF, RF, LH, RH) and back.
constexpr uint32_t foot_node(int leg) { return static_cast<uint32_t>(leg) + 1; }
constexpr int foot_leg(uint32_t node) { return static_cast<int>(node) - 1; }
constexpr bool is_foot_node(uint32_t node) { return node >= 1 && node < 5; }
// The flags of every frame of the protocol (sf/can_frame.hpp).
inline constexpr uint8_t kFrameFlags = sf::can::kFlagBrs;

inline constexpr double kG = 9.80665;
inline constexpr double kImuAccelLsbPerG = 2048.0;
inline constexpr double kImuGyroLsbPerDps = 16.4;

// Message types (the ID's upper bits) of the per-foot and broadcast messages.
enum class MsgType : uint32_t {
  kTimeSync = 0x01,
  kFootState = 0x02,
  kContactHint = 0x03,
  kRawImu = 0x04,
  kRawAdc = 0x05,
  kHeartbeat = 0x06,
  kFootCommand = 0x07,
  kParamRequest = 0x08,
  kParamReply = 0x09,
  kFwUpdateControl = 0x0A,
  kFwUpdateData = 0x0B,
  kFwUpdateStatus = 0x0C,
  kJointTorqueCmd = 0x21,
  kJointState = 0x22,
};

// Choices (the DBC's value tables).
enum class Contact : uint8_t {
  kSwing = 0,
  kStance = 1,
  kUnknown = 2,
};
inline constexpr int kContactMax = 2;
enum class Hint : uint8_t {
  kNone = 0,
  kSwing = 1,
  kStance = 2,
};
inline constexpr int kHintMax = 2;
enum class NodeId : uint8_t {
  kLf = 1,
  kRf = 2,
  kLh = 3,
  kRh = 4,
};
inline constexpr int kNodeIdMax = 4;
enum class FootMode : uint8_t {
  kIdle = 0,
  kStream = 1,
  kStreamRaw = 2,
};
inline constexpr int kFootModeMax = 2;
enum class Command : uint8_t {
  kNop = 0,
  kSetMode = 1,
  kTare = 2,
  kReboot = 3,
  kClearFaults = 4,
};
inline constexpr int kCommandMax = 4;
enum class CommandStatus : uint8_t {
  kOk = 0,
  kRefusedLoaded = 1,
  kBadArgument = 2,
};
inline constexpr int kCommandStatusMax = 2;
enum class ParamOp : uint8_t {
  kGet = 0,
  kSet = 1,
  kSave = 2,
};
inline constexpr int kParamOpMax = 2;
enum class ParamStatus : uint8_t {
  kOk = 0,
  kUnknownId = 1,
  kOutOfRange = 2,
  kReadOnly = 3,
  kFlashError = 4,
  kRefusedLoaded = 5,
  kBusy = 6,
};
inline constexpr int kParamStatusMax = 6;
enum class FwOp : uint8_t {
  kBegin = 0,
  kCommit = 1,
  kAbort = 2,
  kInstall = 3,
  kConfirm = 4,
};
inline constexpr int kFwOpMax = 4;
enum class FwState : uint8_t {
  kIdle = 0,
  kReceiving = 1,
  kVerified = 2,
  kError = 3,
  kAborted = 4,
  kErasing = 5,
  kInstalling = 6,
};
inline constexpr int kFwStateMax = 6;
enum class FwError : uint8_t {
  kNone = 0,
  kBadOffset = 1,
  kTooLarge = 2,
  kFlash = 3,
  kCrcMismatch = 4,
  kNotStarted = 5,
  kRepeated = 6,
  kWrongBoard = 7,
  kTruncated = 8,
  kNotApplication = 9,
  kDowngrade = 10,
  kImageCrc = 11,
  kUnconfirmed = 12,
};
inline constexpr int kFwErrorMax = 12;
enum class ImagePhase : uint8_t {
  kIdle = 0,
  kInstalling = 1,
  kTrial = 2,
  kConfirmed = 3,
  kReverting = 4,
  kReverted = 5,
  kBootloader = 6,
};
inline constexpr int kImagePhaseMax = 6;
enum class EndReason : uint8_t {
  kComplete = 0,
  kAborted = 1,
};
inline constexpr int kEndReasonMax = 1;
enum class JointMode : uint8_t {
  kTorque = 0,
  kDamping = 1,
};
inline constexpr int kJointModeMax = 1;

// TimeSync: Host time base, broadcast; feet stamp samples with it.
struct TimeSync {
  static constexpr const char* kName = "TimeSync";
  static constexpr uint32_t kId = 0x01F;
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 100;
  static constexpr int kSignals = 3;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "HostTime_us"};
  uint64_t host_time_us{};  // us

  // From the physical values of sf_frame_decode() (DBC order).
  static TimeSync from_values(const double* v) {
    TimeSync m;
    m.host_time_us = detail::to_uint<uint64_t>(v[2]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(host_time_us);
  }
};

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

// ContactHint: Stance/swing hint from the gait schedule, broadcast.
struct ContactHint {
  static constexpr const char* kName = "ContactHint";
  static constexpr uint32_t kId = 0x03F;
  static constexpr int kBytes = 8;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 6;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Hint_LF", "Hint_RF", "Hint_LH", "Hint_RH"};
  Hint hint_lf{};
  Hint hint_rf{};
  Hint hint_lh{};
  Hint hint_rh{};

  // From the physical values of sf_frame_decode() (DBC order).
  static ContactHint from_values(const double* v) {
    ContactHint m;
    m.hint_lf = static_cast<Hint>(static_cast<int>(v[2]));
    m.hint_rf = static_cast<Hint>(static_cast<int>(v[3]));
    m.hint_lh = static_cast<Hint>(static_cast<int>(v[4]));
    m.hint_rh = static_cast<Hint>(static_cast<int>(v[5]));
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(hint_lf);
    v[3] = static_cast<double>(hint_rf);
    v[4] = static_cast<double>(hint_lh);
    v[5] = static_cast<double>(hint_rh);
  }
};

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

// RawAdc: Raw ADS131M06 bridge codes and status word (diagnostics, on request).
struct RawAdc {
  static constexpr const char* kName = "RawAdc";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"RawAdc_LF", "RawAdc_RF", "RawAdc_LH", "RawAdc_RH"};
  static constexpr uint32_t kType = 0x05;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 32;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 10;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "SampleTime_us", "Bridge0", "Bridge1", "Bridge2", "Bridge3", "Bridge4", "Bridge5", "AdcStatus"};
  uint32_t sample_time_us{};  // us
  uint32_t bridge0{};  // LSB
  uint32_t bridge1{};  // LSB
  uint32_t bridge2{};  // LSB
  uint32_t bridge3{};  // LSB
  uint32_t bridge4{};  // LSB
  uint32_t bridge5{};  // LSB
  uint16_t adc_status{};

  // From the physical values of sf_frame_decode() (DBC order).
  static RawAdc from_values(const double* v) {
    RawAdc m;
    m.sample_time_us = detail::to_uint<uint32_t>(v[2]);
    m.bridge0 = detail::to_uint<uint32_t>(v[3]);
    m.bridge1 = detail::to_uint<uint32_t>(v[4]);
    m.bridge2 = detail::to_uint<uint32_t>(v[5]);
    m.bridge3 = detail::to_uint<uint32_t>(v[6]);
    m.bridge4 = detail::to_uint<uint32_t>(v[7]);
    m.bridge5 = detail::to_uint<uint32_t>(v[8]);
    m.adc_status = detail::to_uint<uint16_t>(v[9]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(sample_time_us);
    v[3] = static_cast<double>(bridge0);
    v[4] = static_cast<double>(bridge1);
    v[5] = static_cast<double>(bridge2);
    v[6] = static_cast<double>(bridge3);
    v[7] = static_cast<double>(bridge4);
    v[8] = static_cast<double>(bridge5);
    v[9] = static_cast<double>(adc_status);
  }
};

// Heartbeat: Status at 10 Hz: version, uptime, loop timing, health counters.
struct Heartbeat {
  static constexpr const char* kName = "Heartbeat";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"Heartbeat_LF", "Heartbeat_RF", "Heartbeat_LH", "Heartbeat_RH"};
  static constexpr uint32_t kType = 0x06;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 48;
  static constexpr int kRateHz = 10;
  static constexpr int kSignals = 29;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "FwVersionMajor", "FwVersionMinor", "FwVersionPatch", "NodeId", "Mode", "Uptime_ms", "TickCyclesMean", "TickCyclesMax", "ImuSoleFaults", "ImuShankFaults", "AdcCrcErrors", "AdcStatusErrors", "CanRxLost", "CanTxDropped", "Reinits", "Reboots", "ConfigValid", "ImuSoleOk", "ImuShankOk", "AdcOk", "StateRate_hz", "BuildId", "ImagePhase", "LastCommand", "LastCommandStatus", "CommandsRefused", "ConfigPageB"};
  uint8_t fw_version_major{};
  uint8_t fw_version_minor{};
  uint8_t fw_version_patch{};
  NodeId node_id{};
  FootMode mode{};
  uint32_t uptime_ms{};  // ms
  uint16_t tick_cycles_mean{};  // cycles
  uint16_t tick_cycles_max{};  // cycles
  uint16_t imu_sole_faults{};
  uint16_t imu_shank_faults{};
  uint16_t adc_crc_errors{};
  uint16_t adc_status_errors{};
  uint16_t can_rx_lost{};
  uint16_t can_tx_dropped{};
  uint16_t reinits{};
  uint8_t reboots{};
  bool config_valid{};
  bool imu_sole_ok{};
  bool imu_shank_ok{};
  bool adc_ok{};
  uint16_t state_rate_hz{};  // Hz
  uint32_t build_id{};
  ImagePhase image_phase{};
  Command last_command{};
  CommandStatus last_command_status{};
  uint8_t commands_refused{};
  bool config_page_b{};

  // From the physical values of sf_frame_decode() (DBC order).
  static Heartbeat from_values(const double* v) {
    Heartbeat m;
    m.fw_version_major = detail::to_uint<uint8_t>(v[2]);
    m.fw_version_minor = detail::to_uint<uint8_t>(v[3]);
    m.fw_version_patch = detail::to_uint<uint8_t>(v[4]);
    m.node_id = static_cast<NodeId>(static_cast<int>(v[5]));
    m.mode = static_cast<FootMode>(static_cast<int>(v[6]));
    m.uptime_ms = detail::to_uint<uint32_t>(v[7]);
    m.tick_cycles_mean = detail::to_uint<uint16_t>(v[8]);
    m.tick_cycles_max = detail::to_uint<uint16_t>(v[9]);
    m.imu_sole_faults = detail::to_uint<uint16_t>(v[10]);
    m.imu_shank_faults = detail::to_uint<uint16_t>(v[11]);
    m.adc_crc_errors = detail::to_uint<uint16_t>(v[12]);
    m.adc_status_errors = detail::to_uint<uint16_t>(v[13]);
    m.can_rx_lost = detail::to_uint<uint16_t>(v[14]);
    m.can_tx_dropped = detail::to_uint<uint16_t>(v[15]);
    m.reinits = detail::to_uint<uint16_t>(v[16]);
    m.reboots = detail::to_uint<uint8_t>(v[17]);
    m.config_valid = v[18] != 0.0;
    m.imu_sole_ok = v[19] != 0.0;
    m.imu_shank_ok = v[20] != 0.0;
    m.adc_ok = v[21] != 0.0;
    m.state_rate_hz = detail::to_uint<uint16_t>(v[22]);
    m.build_id = detail::to_uint<uint32_t>(v[23]);
    m.image_phase = static_cast<ImagePhase>(static_cast<int>(v[24]));
    m.last_command = static_cast<Command>(static_cast<int>(v[25]));
    m.last_command_status = static_cast<CommandStatus>(static_cast<int>(v[26]));
    m.commands_refused = detail::to_uint<uint8_t>(v[27]);
    m.config_page_b = v[28] != 0.0;
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(fw_version_major);
    v[3] = static_cast<double>(fw_version_minor);
    v[4] = static_cast<double>(fw_version_patch);
    v[5] = static_cast<double>(node_id);
    v[6] = static_cast<double>(mode);
    v[7] = static_cast<double>(uptime_ms);
    v[8] = static_cast<double>(tick_cycles_mean);
    v[9] = static_cast<double>(tick_cycles_max);
    v[10] = static_cast<double>(imu_sole_faults);
    v[11] = static_cast<double>(imu_shank_faults);
    v[12] = static_cast<double>(adc_crc_errors);
    v[13] = static_cast<double>(adc_status_errors);
    v[14] = static_cast<double>(can_rx_lost);
    v[15] = static_cast<double>(can_tx_dropped);
    v[16] = static_cast<double>(reinits);
    v[17] = static_cast<double>(reboots);
    v[18] = config_valid ? 1.0 : 0.0;
    v[19] = imu_sole_ok ? 1.0 : 0.0;
    v[20] = imu_shank_ok ? 1.0 : 0.0;
    v[21] = adc_ok ? 1.0 : 0.0;
    v[22] = static_cast<double>(state_rate_hz);
    v[23] = static_cast<double>(build_id);
    v[24] = static_cast<double>(image_phase);
    v[25] = static_cast<double>(last_command);
    v[26] = static_cast<double>(last_command_status);
    v[27] = static_cast<double>(commands_refused);
    v[28] = config_page_b ? 1.0 : 0.0;
  }
};

// FootCommand: Command to one foot (node ID) or all (0x07F).
struct FootCommand {
  static constexpr const char* kName = "FootCommand";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"FootCommand_LF", "FootCommand_RF", "FootCommand_LH", "FootCommand_RH"};
  static constexpr uint32_t kType = 0x07;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr uint32_t kIdAll = can_id(kType, kNodeAll);
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 6;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Command", "Mode", "StateRate_hz", "RawRate_hz"};
  Command command{};
  FootMode mode{};
  uint16_t state_rate_hz{};  // Hz
  uint16_t raw_rate_hz{};  // Hz

  // From the physical values of sf_frame_decode() (DBC order).
  static FootCommand from_values(const double* v) {
    FootCommand m;
    m.command = static_cast<Command>(static_cast<int>(v[2]));
    m.mode = static_cast<FootMode>(static_cast<int>(v[3]));
    m.state_rate_hz = detail::to_uint<uint16_t>(v[4]);
    m.raw_rate_hz = detail::to_uint<uint16_t>(v[5]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(command);
    v[3] = static_cast<double>(mode);
    v[4] = static_cast<double>(state_rate_hz);
    v[5] = static_cast<double>(raw_rate_hz);
  }
};

// ParamRequest: Parameter get/set/save.
struct ParamRequest {
  static constexpr const char* kName = "ParamRequest";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"ParamRequest_LF", "ParamRequest_RF", "ParamRequest_LH", "ParamRequest_RH"};
  static constexpr uint32_t kType = 0x08;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 5;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Op", "ParamId", "Value"};
  ParamOp op{};
  uint16_t param_id{};
  double value{};

  // From the physical values of sf_frame_decode() (DBC order).
  static ParamRequest from_values(const double* v) {
    ParamRequest m;
    m.op = static_cast<ParamOp>(static_cast<int>(v[2]));
    m.param_id = detail::to_uint<uint16_t>(v[3]);
    m.value = v[4];
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(op);
    v[3] = static_cast<double>(param_id);
    v[4] = value;
  }
};

// ParamReply: Reply to ParamRequest.
struct ParamReply {
  static constexpr const char* kName = "ParamReply";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"ParamReply_LF", "ParamReply_RF", "ParamReply_LH", "ParamReply_RH"};
  static constexpr uint32_t kType = 0x09;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 6;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Op", "ParamId", "Value", "Status"};
  ParamOp op{};
  uint16_t param_id{};
  double value{};
  ParamStatus status{};

  // From the physical values of sf_frame_decode() (DBC order).
  static ParamReply from_values(const double* v) {
    ParamReply m;
    m.op = static_cast<ParamOp>(static_cast<int>(v[2]));
    m.param_id = detail::to_uint<uint16_t>(v[3]);
    m.value = v[4];
    m.status = static_cast<ParamStatus>(static_cast<int>(v[5]));
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(op);
    v[3] = static_cast<double>(param_id);
    v[4] = value;
    v[5] = static_cast<double>(status);
  }
};

// FwUpdateControl: Firmware update: begin (erase staging in the background), commit (verify CRC-32 and the image descriptor), abort, install (journal the request and reboot into the bootloader), confirm (keep the new image).
struct FwUpdateControl {
  static constexpr const char* kName = "FwUpdateControl";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"FwUpdateControl_LF", "FwUpdateControl_RF", "FwUpdateControl_LH", "FwUpdateControl_RH"};
  static constexpr uint32_t kType = 0x0A;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 6;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Op", "ImageSize", "ImageCrc32", "AllowDowngrade"};
  FwOp op{};
  uint32_t image_size{};  // B
  uint32_t image_crc32{};
  bool allow_downgrade{};

  // From the physical values of sf_frame_decode() (DBC order).
  static FwUpdateControl from_values(const double* v) {
    FwUpdateControl m;
    m.op = static_cast<FwOp>(static_cast<int>(v[2]));
    m.image_size = detail::to_uint<uint32_t>(v[3]);
    m.image_crc32 = detail::to_uint<uint32_t>(v[4]);
    m.allow_downgrade = v[5] != 0.0;
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(op);
    v[3] = static_cast<double>(image_size);
    v[4] = static_cast<double>(image_crc32);
    v[5] = allow_downgrade ? 1.0 : 0.0;
  }
};

// FwUpdateData: Firmware update data chunk of up to 48 bytes at Offset.
struct FwUpdateData {
  static constexpr const char* kName = "FwUpdateData";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"FwUpdateData_LF", "FwUpdateData_RF", "FwUpdateData_LH", "FwUpdateData_RH"};
  static constexpr uint32_t kType = 0x0B;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 64;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 10;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Offset", "Length", "Data0", "Data1", "Data2", "Data3", "Data4", "Data5"};
  uint32_t offset{};  // B
  uint8_t length{};  // B
  uint64_t data0{};
  uint64_t data1{};
  uint64_t data2{};
  uint64_t data3{};
  uint64_t data4{};
  uint64_t data5{};

  // From the physical values of sf_frame_decode() (DBC order).
  static FwUpdateData from_values(const double* v) {
    FwUpdateData m;
    m.offset = detail::to_uint<uint32_t>(v[2]);
    m.length = detail::to_uint<uint8_t>(v[3]);
    m.data0 = detail::to_uint<uint64_t>(v[4]);
    m.data1 = detail::to_uint<uint64_t>(v[5]);
    m.data2 = detail::to_uint<uint64_t>(v[6]);
    m.data3 = detail::to_uint<uint64_t>(v[7]);
    m.data4 = detail::to_uint<uint64_t>(v[8]);
    m.data5 = detail::to_uint<uint64_t>(v[9]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(offset);
    v[3] = static_cast<double>(length);
    v[4] = static_cast<double>(data0);
    v[5] = static_cast<double>(data1);
    v[6] = static_cast<double>(data2);
    v[7] = static_cast<double>(data3);
    v[8] = static_cast<double>(data4);
    v[9] = static_cast<double>(data5);
  }
};

// FwUpdateStatus: Firmware update progress.
struct FwUpdateStatus {
  static constexpr const char* kName = "FwUpdateStatus";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"FwUpdateStatus_LF", "FwUpdateStatus_RF", "FwUpdateStatus_LH", "FwUpdateStatus_RH"};
  static constexpr uint32_t kType = 0x0C;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 5;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "State", "NextOffset", "Error"};
  FwState state{};
  uint32_t next_offset{};  // B
  FwError error{};

  // From the physical values of sf_frame_decode() (DBC order).
  static FwUpdateStatus from_values(const double* v) {
    FwUpdateStatus m;
    m.state = static_cast<FwState>(static_cast<int>(v[2]));
    m.next_offset = detail::to_uint<uint32_t>(v[3]);
    m.error = static_cast<FwError>(static_cast<int>(v[4]));
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(state);
    v[3] = static_cast<double>(next_offset);
    v[4] = static_cast<double>(error);
  }
};

// LockstepSync: Bench -> host: all state frames of this control tick are out; compute.
struct LockstepSync {
  static constexpr const char* kName = "LockstepSync";
  static constexpr uint32_t kId = 0x200;
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 4;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Tick", "SimTime_us"};
  uint32_t tick{};
  uint64_t sim_time_us{};  // us

  // From the physical values of sf_frame_decode() (DBC order).
  static LockstepSync from_values(const double* v) {
    LockstepSync m;
    m.tick = detail::to_uint<uint32_t>(v[2]);
    m.sim_time_us = detail::to_uint<uint64_t>(v[3]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(tick);
    v[3] = static_cast<double>(sim_time_us);
  }
};

// LockstepDone: Host -> bench: commands for Tick sent.
struct LockstepDone {
  static constexpr const char* kName = "LockstepDone";
  static constexpr uint32_t kId = 0x201;
  static constexpr int kBytes = 8;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 3;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Tick"};
  uint32_t tick{};

  // From the physical values of sf_frame_decode() (DBC order).
  static LockstepDone from_values(const double* v) {
    LockstepDone m;
    m.tick = detail::to_uint<uint32_t>(v[2]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(tick);
  }
};

// LockstepEnd: Bench -> host: the run is over (sent once, after the last tick, before the bench closes its buses).
struct LockstepEnd {
  static constexpr const char* kName = "LockstepEnd";
  static constexpr uint32_t kId = 0x202;
  static constexpr int kBytes = 8;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 4;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Tick", "Reason"};
  uint32_t tick{};
  EndReason reason{};

  // From the physical values of sf_frame_decode() (DBC order).
  static LockstepEnd from_values(const double* v) {
    LockstepEnd m;
    m.tick = detail::to_uint<uint32_t>(v[2]);
    m.reason = static_cast<EndReason>(static_cast<int>(v[3]));
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(tick);
    v[3] = static_cast<double>(reason);
  }
};

// JointTorqueCmd: Torque command for the <foot> leg.
struct JointTorqueCmd {
  static constexpr const char* kName = "JointTorqueCmd";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"JointTorqueCmd_LF", "JointTorqueCmd_RF", "JointTorqueCmd_LH", "JointTorqueCmd_RH"};
  static constexpr uint32_t kType = 0x21;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 7;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Tick", "Torque_HAA", "Torque_HFE", "Torque_KFE", "Mode"};
  static constexpr double kTorqueHaaScale = 0.01, kTorqueHaaMin = -80.0, kTorqueHaaMax = 80.0;
  static constexpr double kTorqueHfeScale = 0.01, kTorqueHfeMin = -80.0, kTorqueHfeMax = 80.0;
  static constexpr double kTorqueKfeScale = 0.01, kTorqueKfeMin = -80.0, kTorqueKfeMax = 80.0;
  uint32_t tick{};
  double torque_haa{};  // Nm
  double torque_hfe{};  // Nm
  double torque_kfe{};  // Nm
  JointMode mode{};

  // From the physical values of sf_frame_decode() (DBC order).
  static JointTorqueCmd from_values(const double* v) {
    JointTorqueCmd m;
    m.tick = detail::to_uint<uint32_t>(v[2]);
    m.torque_haa = v[3];
    m.torque_hfe = v[4];
    m.torque_kfe = v[5];
    m.mode = static_cast<JointMode>(static_cast<int>(v[6]));
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(tick);
    v[3] = torque_haa;
    v[4] = torque_hfe;
    v[5] = torque_kfe;
    v[6] = static_cast<double>(mode);
  }
};

// JointState: Measured joint state of the <foot> leg.
struct JointState {
  static constexpr const char* kName = "JointState";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"JointState_LF", "JointState_RF", "JointState_LH", "JointState_RH"};
  static constexpr uint32_t kType = 0x22;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 32;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 12;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Tick", "Position_HAA", "Position_HFE", "Position_KFE", "Velocity_HAA", "Velocity_HFE", "Velocity_KFE", "Torque_HAA", "Torque_HFE", "Torque_KFE"};
  static constexpr double kPositionHaaScale = 1e-06, kPositionHaaMin = -9.42477796076938, kPositionHaaMax = 9.42477796076938;
  static constexpr double kPositionHfeScale = 1e-06, kPositionHfeMin = -9.42477796076938, kPositionHfeMax = 9.42477796076938;
  static constexpr double kPositionKfeScale = 1e-06, kPositionKfeMin = -9.42477796076938, kPositionKfeMax = 9.42477796076938;
  static constexpr double kVelocityHaaScale = 0.001, kVelocityHaaMin = -32.0, kVelocityHaaMax = 32.0;
  static constexpr double kVelocityHfeScale = 0.001, kVelocityHfeMin = -32.0, kVelocityHfeMax = 32.0;
  static constexpr double kVelocityKfeScale = 0.001, kVelocityKfeMin = -32.0, kVelocityKfeMax = 32.0;
  static constexpr double kTorqueHaaScale = 0.01, kTorqueHaaMin = -300.0, kTorqueHaaMax = 300.0;
  static constexpr double kTorqueHfeScale = 0.01, kTorqueHfeMin = -300.0, kTorqueHfeMax = 300.0;
  static constexpr double kTorqueKfeScale = 0.01, kTorqueKfeMin = -300.0, kTorqueKfeMax = 300.0;
  uint32_t tick{};
  double position_haa{};  // rad
  double position_hfe{};  // rad
  double position_kfe{};  // rad
  double velocity_haa{};  // rad/s
  double velocity_hfe{};  // rad/s
  double velocity_kfe{};  // rad/s
  double torque_haa{};  // Nm
  double torque_hfe{};  // Nm
  double torque_kfe{};  // Nm

  // From the physical values of sf_frame_decode() (DBC order).
  static JointState from_values(const double* v) {
    JointState m;
    m.tick = detail::to_uint<uint32_t>(v[2]);
    m.position_haa = v[3];
    m.position_hfe = v[4];
    m.position_kfe = v[5];
    m.velocity_haa = v[6];
    m.velocity_hfe = v[7];
    m.velocity_kfe = v[8];
    m.torque_haa = v[9];
    m.torque_hfe = v[10];
    m.torque_kfe = v[11];
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(tick);
    v[3] = position_haa;
    v[4] = position_hfe;
    v[5] = position_kfe;
    v[6] = velocity_haa;
    v[7] = velocity_hfe;
    v[8] = velocity_kfe;
    v[9] = torque_haa;
    v[10] = torque_hfe;
    v[11] = torque_kfe;
  }
};

// BaseStatePose: Estimated base pose in world frame W.
struct BaseStatePose {
  static constexpr const char* kName = "BaseStatePose";
  static constexpr uint32_t kId = 0x230;
  static constexpr int kBytes = 32;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 10;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Tick", "Position_X", "Position_Y", "Position_Z", "Quat_W", "Quat_X", "Quat_Y", "Quat_Z"};
  static constexpr double kPositionXScale = 1e-05, kPositionXMin = -20000.0, kPositionXMax = 20000.0;
  static constexpr double kPositionYScale = 1e-05, kPositionYMin = -20000.0, kPositionYMax = 20000.0;
  static constexpr double kPositionZScale = 1e-05, kPositionZMin = -20000.0, kPositionZMax = 20000.0;
  static constexpr double kQuatWScale = 3.051850947599719e-05, kQuatWMin = -1.0, kQuatWMax = 1.0;
  static constexpr double kQuatXScale = 3.051850947599719e-05, kQuatXMin = -1.0, kQuatXMax = 1.0;
  static constexpr double kQuatYScale = 3.051850947599719e-05, kQuatYMin = -1.0, kQuatYMax = 1.0;
  static constexpr double kQuatZScale = 3.051850947599719e-05, kQuatZMin = -1.0, kQuatZMax = 1.0;
  uint32_t tick{};
  double position_x{};  // m
  double position_y{};  // m
  double position_z{};  // m
  double quat_w{};
  double quat_x{};
  double quat_y{};
  double quat_z{};

  // From the physical values of sf_frame_decode() (DBC order).
  static BaseStatePose from_values(const double* v) {
    BaseStatePose m;
    m.tick = detail::to_uint<uint32_t>(v[2]);
    m.position_x = v[3];
    m.position_y = v[4];
    m.position_z = v[5];
    m.quat_w = v[6];
    m.quat_x = v[7];
    m.quat_y = v[8];
    m.quat_z = v[9];
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(tick);
    v[3] = position_x;
    v[4] = position_y;
    v[5] = position_z;
    v[6] = quat_w;
    v[7] = quat_x;
    v[8] = quat_y;
    v[9] = quat_z;
  }
};

// BaseStateTwist: Estimated base twist: linear velocity in W, angular in base frame B.
struct BaseStateTwist {
  static constexpr const char* kName = "BaseStateTwist";
  static constexpr uint32_t kId = 0x231;
  static constexpr int kBytes = 24;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 9;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Tick", "LinVel_X", "LinVel_Y", "LinVel_Z", "AngVel_X", "AngVel_Y", "AngVel_Z"};
  static constexpr double kLinVelXScale = 0.001, kLinVelXMin = -32.0, kLinVelXMax = 32.0;
  static constexpr double kLinVelYScale = 0.001, kLinVelYMin = -32.0, kLinVelYMax = 32.0;
  static constexpr double kLinVelZScale = 0.001, kLinVelZMin = -32.0, kLinVelZMax = 32.0;
  static constexpr double kAngVelXScale = 0.001, kAngVelXMin = -32.0, kAngVelXMax = 32.0;
  static constexpr double kAngVelYScale = 0.001, kAngVelYMin = -32.0, kAngVelYMax = 32.0;
  static constexpr double kAngVelZScale = 0.001, kAngVelZMin = -32.0, kAngVelZMax = 32.0;
  uint32_t tick{};
  double lin_vel_x{};  // m/s
  double lin_vel_y{};  // m/s
  double lin_vel_z{};  // m/s
  double ang_vel_x{};  // rad/s
  double ang_vel_y{};  // rad/s
  double ang_vel_z{};  // rad/s

  // From the physical values of sf_frame_decode() (DBC order).
  static BaseStateTwist from_values(const double* v) {
    BaseStateTwist m;
    m.tick = detail::to_uint<uint32_t>(v[2]);
    m.lin_vel_x = v[3];
    m.lin_vel_y = v[4];
    m.lin_vel_z = v[5];
    m.ang_vel_x = v[6];
    m.ang_vel_y = v[7];
    m.ang_vel_z = v[8];
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(tick);
    v[3] = lin_vel_x;
    v[4] = lin_vel_y;
    v[5] = lin_vel_z;
    v[6] = ang_vel_x;
    v[7] = ang_vel_y;
    v[8] = ang_vel_z;
  }
};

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

// Every message type, in the description's order (generic code, tests).
using Messages = std::tuple<TimeSync, FootState, ContactHint, RawImu, RawAdc, Heartbeat, FootCommand, ParamRequest, ParamReply, FwUpdateControl, FwUpdateData, FwUpdateStatus, LockstepSync, LockstepDone, LockstepEnd, JointTorqueCmd, JointState, BaseStatePose, BaseStateTwist, TorsoImu>;

namespace detail {
constexpr bool same_name(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}
}  // namespace detail

// The index of a signal in M::kSignalNames (the value array), or -1: a name the code refers
// to is checked at compile time (static_assert(signal_index<M>("X") >= 0)).
template <typename M>
constexpr int signal_index(const char* name) {
  for (int i = 0; i < M::kSignals; ++i)
    if (detail::same_name(M::kSignalNames[static_cast<std::size_t>(i)], name)) return i;
  return -1;
}

// The names of the signals First .. Last - 1 of M (a run of signals, in DBC order).
template <typename M, int First, int Last>
constexpr std::array<const char*, static_cast<std::size_t>(Last - First)> signal_names() {
  static_assert(0 <= First && First < Last && Last <= M::kSignals, "a run of M's signals");
  std::array<const char*, static_cast<std::size_t>(Last - First)> out{};
  for (int i = First; i < Last; ++i)
    out[static_cast<std::size_t>(i - First)] = M::kSignalNames[static_cast<std::size_t>(i)];
  return out;
}

}  // namespace sf::proto
