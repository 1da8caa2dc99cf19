// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
