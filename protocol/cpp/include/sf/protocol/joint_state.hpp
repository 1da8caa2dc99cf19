// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
