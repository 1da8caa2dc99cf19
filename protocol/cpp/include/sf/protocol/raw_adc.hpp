// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// RawAdc: Raw ADS131M06 bridge codes and status word (diagnostics, on request).
struct RawAdc {
  static constexpr const char* kName = "RawAdc";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"RawAdc_LF", "RawAdc_RF", "RawAdc_LH", "RawAdc_RH"};
  static constexpr uint32_t kType = 0x05;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 32;
  static constexpr int kRateHz = 400;
  static constexpr int kSignals = 10;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "SampleTime_us", "Bridge0", "Bridge1", "Bridge2", "Bridge3", "Bridge4", "Bridge5", "AdcStatus"};
  uint32_t sample_time_us{};  // us
  uint32_t bridge0{};  // LSB
  uint32_t bridge1{};  // LSB
  uint32_t bridge2{};  // LSB
  uint32_t bridge3{};  // LSB
  uint32_t bridge4{};  // LSB
  uint32_t bridge5{};  // LSB
  uint16_t adc_status{};

  // From the physical values of sf_frame_decode() (DBC order).
  static RawAdc from_values(const double* v) {
    RawAdc m;
    m.sample_time_us = detail::to_uint<uint32_t>(v[2]);
    m.bridge0 = detail::to_uint<uint32_t>(v[3]);
    m.bridge1 = detail::to_uint<uint32_t>(v[4]);
    m.bridge2 = detail::to_uint<uint32_t>(v[5]);
    m.bridge3 = detail::to_uint<uint32_t>(v[6]);
    m.bridge4 = detail::to_uint<uint32_t>(v[7]);
    m.bridge5 = detail::to_uint<uint32_t>(v[8]);
    m.adc_status = detail::to_uint<uint16_t>(v[9]);
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(sample_time_us);
    v[3] = static_cast<double>(bridge0);
    v[4] = static_cast<double>(bridge1);
    v[5] = static_cast<double>(bridge2);
    v[6] = static_cast<double>(bridge3);
    v[7] = static_cast<double>(bridge4);
    v[8] = static_cast<double>(bridge5);
    v[9] = static_cast<double>(adc_status);
  }
};

}  // namespace sf::proto
