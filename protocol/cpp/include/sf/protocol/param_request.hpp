// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
