// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// FootCommand: Command to one foot (node ID) or all (0x07F).
struct FootCommand {
  static constexpr const char* kName = "FootCommand";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"FootCommand_LF", "FootCommand_RF", "FootCommand_LH", "FootCommand_RH"};
  static constexpr uint32_t kType = 0x07;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr uint32_t kIdAll = can_id(kType, kNodeAll);
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 6;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Command", "Mode", "StateRate_hz", "RawRate_hz"};
  Command command{};
  FootMode mode{};
  uint16_t state_rate_hz{};  // Hz
  uint16_t raw_rate_hz{};  // Hz

  // From the physical values of sf_frame_decode() (DBC order).
  static FootCommand from_values(const double* v) {
    FootCommand m;
    m.command = static_cast<Command>(static_cast<int>(v[2]));
    m.mode = static_cast<FootMode>(static_cast<int>(v[3]));
    m.state_rate_hz = detail::to_uint<uint16_t>(v[4]);
    m.raw_rate_hz = detail::to_uint<uint16_t>(v[5]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(command);
    v[3] = static_cast<double>(mode);
    v[4] = static_cast<double>(state_rate_hz);
    v[5] = static_cast<double>(raw_rate_hz);
  }
};

}  // namespace sf::proto
