// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// FwUpdateControl: Firmware update: begin (erase staging in the background), commit (verify CRC-32 and the image descriptor), abort, install (journal the request and reboot into the bootloader), confirm (keep the new image).
struct FwUpdateControl {
  static constexpr const char* kName = "FwUpdateControl";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"FwUpdateControl_LF", "FwUpdateControl_RF", "FwUpdateControl_LH", "FwUpdateControl_RH"};
  static constexpr uint32_t kType = 0x0A;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 16;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 6;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Op", "ImageSize", "ImageCrc32", "AllowDowngrade"};
  FwOp op{};
  uint32_t image_size{};  // B
  uint32_t image_crc32{};
  bool allow_downgrade{};

  // From the physical values of sf_frame_decode() (DBC order).
  static FwUpdateControl from_values(const double* v) {
    FwUpdateControl m;
    m.op = static_cast<FwOp>(static_cast<int>(v[2]));
    m.image_size = detail::to_uint<uint32_t>(v[3]);
    m.image_crc32 = detail::to_uint<uint32_t>(v[4]);
    m.allow_downgrade = v[5] != 0.0;
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(op);
    v[3] = static_cast<double>(image_size);
    v[4] = static_cast<double>(image_crc32);
    v[5] = allow_downgrade ? 1.0 : 0.0;
  }
};

}  // namespace sf::proto
