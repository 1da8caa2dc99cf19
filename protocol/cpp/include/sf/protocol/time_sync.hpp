// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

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

}  // namespace sf::proto
