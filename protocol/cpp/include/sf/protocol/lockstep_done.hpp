// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
