// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
#pragma once

#include "sf/protocol/base.hpp"

namespace sf::proto {

// Heartbeat: Status at 10 Hz: version, uptime, loop timing, health counters.
struct Heartbeat {
  static constexpr const char* kName = "Heartbeat";
  // The DBC name of each foot's instance, in leg order.
  static constexpr std::array<const char*, kNumFeet> kFootNames = {"Heartbeat_LF", "Heartbeat_RF", "Heartbeat_LH", "Heartbeat_RH"};
  static constexpr uint32_t kType = 0x06;
  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }
  static constexpr int kBytes = 48;
  static constexpr int kRateHz = 10;
  static constexpr int kSignals = 29;  // with the two E2E signals
  // The signal names in DBC order: the index into the value array.
  static constexpr std::array<const char*, kSignals> kSignalNames = {"E2eCounter", "E2eCrc", "FwVersionMajor", "FwVersionMinor", "FwVersionPatch", "NodeId", "Mode", "Uptime_ms", "TickCyclesMean", "TickCyclesMax", "ImuSoleFaults", "ImuShankFaults", "AdcCrcErrors", "AdcStatusErrors", "CanRxLost", "CanTxDropped", "Reinits", "Reboots", "ConfigValid", "ImuSoleOk", "ImuShankOk", "AdcOk", "StateRate_hz", "BuildId", "ImagePhase", "LastCommand", "LastCommandStatus", "CommandsRefused", "ConfigPageB"};
  uint8_t fw_version_major{};
  uint8_t fw_version_minor{};
  uint8_t fw_version_patch{};
  NodeId node_id{};
  FootMode mode{};
  uint32_t uptime_ms{};  // ms
  uint16_t tick_cycles_mean{};  // cycles
  uint16_t tick_cycles_max{};  // cycles
  uint16_t imu_sole_faults{};
  uint16_t imu_shank_faults{};
  uint16_t adc_crc_errors{};
  uint16_t adc_status_errors{};
  uint16_t can_rx_lost{};
  uint16_t can_tx_dropped{};
  uint16_t reinits{};
  uint8_t reboots{};
  bool config_valid{};
  bool imu_sole_ok{};
  bool imu_shank_ok{};
  bool adc_ok{};
  uint16_t state_rate_hz{};  // Hz
  uint32_t build_id{};
  ImagePhase image_phase{};
  Command last_command{};
  CommandStatus last_command_status{};
  uint8_t commands_refused{};
  bool config_page_b{};

  // From the physical values of sf_frame_decode() (DBC order).
  static Heartbeat from_values(const double* v) {
    Heartbeat m;
    m.fw_version_major = detail::to_uint<uint8_t>(v[2]);
    m.fw_version_minor = detail::to_uint<uint8_t>(v[3]);
    m.fw_version_patch = detail::to_uint<uint8_t>(v[4]);
    m.node_id = static_cast<NodeId>(static_cast<int>(v[5]));
    m.mode = static_cast<FootMode>(static_cast<int>(v[6]));
    m.uptime_ms = detail::to_uint<uint32_t>(v[7]);
    m.tick_cycles_mean = detail::to_uint<uint16_t>(v[8]);
    m.tick_cycles_max = detail::to_uint<uint16_t>(v[9]);
    m.imu_sole_faults = detail::to_uint<uint16_t>(v[10]);
    m.imu_shank_faults = detail::to_uint<uint16_t>(v[11]);
    m.adc_crc_errors = detail::to_uint<uint16_t>(v[12]);
    m.adc_status_errors = detail::to_uint<uint16_t>(v[13]);
    m.can_rx_lost = detail::to_uint<uint16_t>(v[14]);
    m.can_tx_dropped = detail::to_uint<uint16_t>(v[15]);
    m.reinits = detail::to_uint<uint16_t>(v[16]);
    m.reboots = detail::to_uint<uint8_t>(v[17]);
    m.config_valid = v[18] != 0.0;
    m.imu_sole_ok = v[19] != 0.0;
    m.imu_shank_ok = v[20] != 0.0;
    m.adc_ok = v[21] != 0.0;
    m.state_rate_hz = detail::to_uint<uint16_t>(v[22]);
    m.build_id = detail::to_uint<uint32_t>(v[23]);
    m.image_phase = static_cast<ImagePhase>(static_cast<int>(v[24]));
    m.last_command = static_cast<Command>(static_cast<int>(v[25]));
    m.last_command_status = static_cast<CommandStatus>(static_cast<int>(v[26]));
    m.commands_refused = detail::to_uint<uint8_t>(v[27]);
    m.config_page_b = v[28] != 0.0;
    return m;
  }
  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).
  void to_values(double* v) const {
    v[2] = static_cast<double>(fw_version_major);
    v[3] = static_cast<double>(fw_version_minor);
    v[4] = static_cast<double>(fw_version_patch);
    v[5] = static_cast<double>(node_id);
    v[6] = static_cast<double>(mode);
    v[7] = static_cast<double>(uptime_ms);
    v[8] = static_cast<double>(tick_cycles_mean);
    v[9] = static_cast<double>(tick_cycles_max);
    v[10] = static_cast<double>(imu_sole_faults);
    v[11] = static_cast<double>(imu_shank_faults);
    v[12] = static_cast<double>(adc_crc_errors);
    v[13] = static_cast<double>(adc_status_errors);
    v[14] = static_cast<double>(can_rx_lost);
    v[15] = static_cast<double>(can_tx_dropped);
    v[16] = static_cast<double>(reinits);
    v[17] = static_cast<double>(reboots);
    v[18] = config_valid ? 1.0 : 0.0;
    v[19] = imu_sole_ok ? 1.0 : 0.0;
    v[20] = imu_shank_ok ? 1.0 : 0.0;
    v[21] = adc_ok ? 1.0 : 0.0;
    v[22] = static_cast<double>(state_rate_hz);
    v[23] = static_cast<double>(build_id);
    v[24] = static_cast<double>(image_phase);
    v[25] = static_cast<double>(last_command);
    v[26] = static_cast<double>(last_command_status);
    v[27] = static_cast<double>(commands_refused);
    v[28] = config_page_b ? 1.0 : 0.0;
  }
};

}  // namespace sf::proto
