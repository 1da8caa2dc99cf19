// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
