// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
