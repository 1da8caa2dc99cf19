// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
