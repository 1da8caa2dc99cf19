// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// ContactHint: Stance/swing hint from the gait schedule, broadcast.
struct ContactHint {
  static constexpr const char* kName = "ContactHint";
  static constexpr uint32_t kId = 0x03F;
  static constexpr int kBytes = 8;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 6;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Hint_LF", "Hint_RF", "Hint_LH", "Hint_RH"};
  Hint hint_lf{};
  Hint hint_rf{};
  Hint hint_lh{};
  Hint hint_rh{};

  // From the physical values of sf_frame_decode() (DBC order).
  static ContactHint from_values(const double* v) {
    ContactHint m;
    m.hint_lf = static_cast<Hint>(static_cast<int>(v[2]));
    m.hint_rf = static_cast<Hint>(static_cast<int>(v[3]));
    m.hint_lh = static_cast<Hint>(static_cast<int>(v[4]));
    m.hint_rh = static_cast<Hint>(static_cast<int>(v[5]));
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(hint_lf);
    v[3] = static_cast<double>(hint_rf);
    v[4] = static_cast<double>(hint_lh);
    v[5] = static_cast<double>(hint_rh);
  }
};

}  // namespace sf::proto
