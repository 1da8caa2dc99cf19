// Foot driver: decodes the four feet's frames (FootState, Heartbeat, ParamReply) with the
// E2E check, keeps per-foot state with ages, marks a foot stale when it is silent longer
// than the configured time, says per fault which of its data may be used, and sends commands (mode, tare, reboot, clear
// faults, parameters, contact hints, time sync). It talks to a CanLink and never knows
// whether that is SocketCAN or the bench.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "sf/host/can_link.h"
#include "sf/host/message_codec.h"
#include "sf/host/robot_params.h"
#include "sf/protocol.hpp"

namespace sf::host {

// The protocol's choices (protocol/sf_protocol.yaml): kSwing/kStance/kUnknown, kNone/kSwing/
// kStance, kIdle/kStream/kStreamRaw.
using FootContact = proto::Contact;
using ContactHintValue = proto::Hint;
using FootMode = proto::FootMode;

// The foot's health counters: the Heartbeat's signals ImuSoleFaults .. Reinits, in signal order
// (FootState::counters); the fault bits: the FootState message's Fault_ImuSole .. Fault_Can (fault_mask()).
inline constexpr auto kFootCounterNames =
    proto::signal_names<proto::Heartbeat, proto::signal_index<proto::Heartbeat>("ImuSoleFaults"),
                        proto::signal_index<proto::Heartbeat>("Reinits") + 1>();
inline constexpr auto kFootFaultNames =
    proto::signal_names<proto::FootState, proto::signal_index<proto::FootState>("Fault_ImuSole"),
                        proto::signal_index<proto::FootState>("Fault_Can") + 1>();
inline constexpr size_t kFootCounters = kFootCounterNames.size();

struct FootState {
  // From the last accepted FootState frame.
  bool received = false;
  uint64_t last_rx_us = 0;                                    // host time of reception
  uint64_t last_rx_kernel_ns = 0;                             // kernel timestamp when the link has one
  uint32_t sample_time_us = 0;                                // the foot's sample time on the host time base
  Eigen::Quaterniond q_w1f = Eigen::Quaterniond::Identity();  // sole: F -> W' (drifting)
  Eigen::Quaterniond q_w1s = Eigen::Quaterniond::Identity();  // shank IMU filter: S -> W'
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();          // at the ankle centre, in F
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();
  FootContact contact = FootContact::kUnknown;
  ContactHintValue hint_echo = ContactHintValue::kNone;
  bool orientation_valid = false, shank_valid = false, wrench_valid = false;
  bool accel_accepted = false;
  bool saturated_fxy = false, saturated_fz = false, saturated_torque = false;
  bool fault_imu_sole = false, fault_imu_shank = false, fault_adc = false, fault_config = false, fault_can = false;
  // Derived at every check_validity().
  bool stale = true;     // silent longer than stale_after_us (or never heard)
  bool faulted = false;  // any Fault_* bit (each says which data it spoils, see *_usable())
  bool valid = false;    // fresh: heard within stale_after_us
  uint64_t age_us = 0;   // now - last_rx_us
  // Counters.
  uint64_t frames = 0;
  uint64_t stale_events = 0;  // transitions fresh -> stale
  // From the last Heartbeat.
  bool heartbeat_seen = false;
  uint64_t heartbeat_rx_us = 0;
  uint8_t fw_major = 0, fw_minor = 0, fw_patch = 0;
  FootMode mode = FootMode::kIdle;
  uint32_t uptime_ms = 0;
  uint16_t state_rate_hz = 0;
  // The foot's own counters (since its boot or its last ClearFaults), in kFootCounterNames order.
  std::array<uint16_t, kFootCounters> counters{};
  bool config_valid = false;
  uint64_t heartbeats = 0;
  // From the last ParamReply.
  bool param_reply_seen = false;
  uint8_t param_op = 0;
  uint16_t param_id = 0;
  double param_value = 0.0;
  uint8_t param_status = 0;  // proto::ParamStatus (0 ok, 1 unknown id, 2 out of range, ...)

  // Degraded operation per fault: a sole-IMU fault spoils the orientation (the sensed
  // normal), an ADC or calibration-page fault or a saturated F/T axis the wrench; a CAN fault
  // (the foot's TX path) spoils nothing in a frame that arrived intact.
  bool orientation_usable() const { return valid && orientation_valid && !fault_imu_sole; }
  bool wrench_usable() const {
    return valid && wrench_valid && !fault_adc && !fault_config && !saturated_fxy && !saturated_fz && !saturated_torque;
  }
  // Load on the sole: the firmware's Contact flag or more than kLoadedForce_n along the sole
  // normal. Both answers need a usable wrench: a foot without one (a saturated F/T carrying
  // kilonewtons included) can tell neither.
  static constexpr double kLoadedForce_n = 20.0;
  bool senses_load() const {
    return wrench_usable() && (contact == FootContact::kStance || force_n.z() > kLoadedForce_n);
  }
  bool senses_no_load() const { return wrench_usable() && !senses_load(); }
  uint8_t fault_mask() const;  // bit k = kFootFaultNames[k]
};

struct FootDriverSettings {
  // Three missed 400 Hz frames (the feet's 1 kHz ticks space them 2 or 3 ms apart): a silent
  // foot falls back to the plane fit and the contact plan within 10 ms.
  uint64_t stale_after_us = 8000;
};

class FootDriver {
 public:
  FootDriver(CanLink &link, const FootDriverSettings &settings);

  // Feeds one received frame; frames of other buses/IDs are ignored (counted).
  void handle(const CanFrame &frame, uint64_t now_us);
  // Receives and handles every frame waiting on the link (non-blocking).
  int drain(uint64_t now_us);
  // Recomputes stale / faulted / valid / age for every foot.
  void check_validity(uint64_t now_us);

  const FootState &foot(int leg) const { return feet_[static_cast<size_t>(leg)]; }
  const FrameDecoder &decoder() const { return decoder_; }
  uint64_t ignored_frames() const { return ignored_; }

  // Commands. leg = 0..3 (canonical order) or -1 for all feet (FootCommand_ALL).
  bool set_mode(int leg, FootMode mode, int state_rate_hz, int raw_rate_hz);
  bool tare(int leg);
  bool reboot(int leg);
  bool clear_faults(int leg);
  bool param_get(int leg, uint16_t param_id);
  bool param_set(int leg, uint16_t param_id, float value);
  bool param_save(int leg);
  bool contact_hint(const std::array<ContactHintValue, kNumLegs> &hints);
  bool time_sync(uint64_t host_time_us);

 private:
  bool send_command(int leg, proto::Command command, FootMode mode, int state_rate_hz, int raw_rate_hz);
  bool send_param(int leg, proto::ParamOp op, uint16_t id, float value);
  bool send(uint32_t id, const double *values);

  CanLink &link_;
  FootDriverSettings settings_;
  FrameDecoder decoder_;
  FrameEncoder encoder_;
  std::array<FootState, kNumLegs> feet_{};
  uint64_t ignored_ = 0;
};

}  // namespace sf::host
