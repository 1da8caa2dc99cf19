// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// FwUpdateData: Firmware update data chunk of up to 48 bytes at Offset.
struct FwUpdateData {
  static constexpr const char* kName = "FwUpdateData";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"FwUpdateData_LF", "FwUpdateData_RF", "FwUpdateData_LH", "FwUpdateData_RH"};
  static constexpr uint32_t kType = 0x0B;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 64;
  static constexpr int kRateHz = 0;
  static constexpr int kSignals = 10;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "Offset", "Length", "Data0", "Data1", "Data2", "Data3", "Data4", "Data5"};
  uint32_t offset{};  // B
  uint8_t length{};  // B
  uint64_t data0{};
  uint64_t data1{};
  uint64_t data2{};
  uint64_t data3{};
  uint64_t data4{};
  uint64_t data5{};

  // From the physical values of sf_frame_decode() (DBC order).
  static FwUpdateData from_values(const double* v) {
    FwUpdateData m;
    m.offset = detail::to_uint<uint32_t>(v[2]);
    m.length = detail::to_uint<uint8_t>(v[3]);
    m.data0 = detail::to_uint<uint64_t>(v[4]);
    m.data1 = detail::to_uint<uint64_t>(v[5]);
    m.data2 = detail::to_uint<uint64_t>(v[6]);
    m.data3 = detail::to_uint<uint64_t>(v[7]);
    m.data4 = detail::to_uint<uint64_t>(v[8]);
    m.data5 = detail::to_uint<uint64_t>(v[9]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(offset);
    v[3] = static_cast<double>(length);
    v[4] = static_cast<double>(data0);
    v[5] = static_cast<double>(data1);
    v[6] = static_cast<double>(data2);
    v[7] = static_cast<double>(data3);
    v[8] = static_cast<double>(data4);
    v[9] = static_cast<double>(data5);
  }
};

}  // namespace sf::proto
