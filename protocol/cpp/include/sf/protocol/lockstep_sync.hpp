// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
