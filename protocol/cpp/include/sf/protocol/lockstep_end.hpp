// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
