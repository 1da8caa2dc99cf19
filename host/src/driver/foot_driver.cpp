#include "sf/host/foot_driver.h"

#include <cmath>

namespace sf::host {
namespace {

namespace proto = sf::proto;

bool from_foot_type(uint32_t type) {
  return type == proto::FootState::kType || type == proto::Heartbeat::kType || type == proto::ParamReply::kType;
}

// An int argument as a 16-bit field, saturated like the generic encoder saturates a value.
uint16_t sat_u16(int v) { return static_cast<uint16_t>(v < 0 ? 0 : v > 0xFFFF ? 0xFFFF : v); }

}  // namespace

// handle() and fault_mask() list the seven counters and five fault bits by field, in signal
// order: a counter or fault bit added to the description must be added there too.
static_assert(kFootCounters == 7 && kFootFaultNames.size() == 5, "the Heartbeat's counters / FootState's fault bits");

uint8_t FootState::fault_mask() const {
  return static_cast<uint8_t>((fault_imu_sole ? 1u : 0u) | (fault_imu_shank ? 2u : 0u) | (fault_adc ? 4u : 0u) |
                              (fault_config ? 8u : 0u) | (fault_can ? 16u : 0u));
}

FootDriver::FootDriver(CanLink &link, const FootDriverSettings &settings) : link_(link), settings_(settings) {}

void FootDriver::handle(const CanFrame &frame, uint64_t now_us) {
  const uint32_t type = proto::id_type(frame.id), node = proto::id_node(frame.id);
  if (!proto::is_foot_node(node) || !from_foot_type(type)) {
    ++ignored_;
    return;
  }
  double v[SF_MSG_MAX_SIGNALS];
  if (decoder_.decode(frame, v) != SF_FRAME_OK) return;  // counted by the decoder
  FootState &f = feet_[static_cast<size_t>(proto::foot_leg(node))];
  if (type == proto::FootState::kType) {
    const auto m = proto::FootState::from_values(v);
    f.received = true;
    f.last_rx_us = now_us;
    f.last_rx_kernel_ns = frame.t_ns;
    f.sample_time_us = m.sample_time_us;
    f.q_w1f = Eigen::Quaterniond(m.sole_quat_w, m.sole_quat_x, m.sole_quat_y, m.sole_quat_z);
    f.q_w1s = Eigen::Quaterniond(m.shank_quat_w, m.shank_quat_x, m.shank_quat_y, m.shank_quat_z);
    // 1/32767 quantisation leaves |q| slightly off 1.
    if (f.q_w1f.norm() > 0.5) f.q_w1f.normalize();
    if (f.q_w1s.norm() > 0.5) f.q_w1s.normalize();
    f.force_n = Eigen::Vector3d(m.force_x, m.force_y, m.force_z);
    f.torque_nm = Eigen::Vector3d(m.torque_x, m.torque_y, m.torque_z);
    f.contact = m.contact;
    f.hint_echo = m.contact_hint;
    f.orientation_valid = m.orientation_valid;
    f.shank_valid = m.shank_valid;
    f.wrench_valid = m.wrench_valid;
    f.accel_accepted = m.accel_accepted;
    f.saturated_fxy = m.saturated_fxy;
    f.saturated_fz = m.saturated_fz;
    f.saturated_torque = m.saturated_torque;
    f.fault_imu_sole = m.fault_imu_sole;
    f.fault_imu_shank = m.fault_imu_shank;
    f.fault_adc = m.fault_adc;
    f.fault_config = m.fault_config;
    f.fault_can = m.fault_can;
    ++f.frames;
  } else if (type == proto::Heartbeat::kType) {
    const auto m = proto::Heartbeat::from_values(v);
    f.heartbeat_seen = true;
    f.heartbeat_rx_us = now_us;
    f.fw_major = m.fw_version_major;
    f.fw_minor = m.fw_version_minor;
    f.fw_patch = m.fw_version_patch;
    f.mode = m.mode;
    f.uptime_ms = m.uptime_ms;
    f.config_valid = m.config_valid;
    f.state_rate_hz = m.state_rate_hz;
    f.counters = {m.imu_sole_faults, m.imu_shank_faults, m.adc_crc_errors, m.adc_status_errors,
                  m.can_rx_lost,     m.can_tx_dropped,   m.reinits};  // kFootCounterNames order
    ++f.heartbeats;
  } else {
    const auto m = proto::ParamReply::from_values(v);
    f.param_reply_seen = true;
    f.param_op = static_cast<uint8_t>(m.op);
    f.param_id = m.param_id;
    f.param_value = m.value;
    f.param_status = static_cast<uint8_t>(m.status);
  }
  check_validity(now_us);
}

int FootDriver::drain(uint64_t now_us) {
  int n = 0;
  CanFrame frame;
  for (;;) {
    const RecvStatus st = link_.receive(frame, 0);
    if (st == RecvStatus::kFrame) {
      handle(frame, now_us);
      ++n;
    } else if (st != RecvStatus::kErrorFrame) {
      break;  // timeout (queue empty) or closed; error frames are counted by the link
    }
  }
  check_validity(now_us);
  return n;
}

void FootDriver::check_validity(uint64_t now_us) {
  for (FootState &f : feet_) {
    f.age_us = f.received && now_us >= f.last_rx_us ? now_us - f.last_rx_us : 0;
    const bool stale = !f.received || f.age_us > settings_.stale_after_us;
    if (stale && !f.stale) ++f.stale_events;
    f.stale = stale;
    f.faulted = f.fault_mask() != 0;
    f.valid = !f.stale;
  }
}

bool FootDriver::send(uint32_t id, const double *values) {
  CanFrame frame;
  return encoder_.encode(id, values, frame) && link_.send(frame);
}

bool FootDriver::send_command(int leg, proto::Command command, FootMode mode, int state_rate_hz, int raw_rate_hz) {
  if (leg < -1 || leg >= kNumLegs) return false;
  proto::FootCommand m;
  m.command = command;
  m.mode = mode;
  m.state_rate_hz = sat_u16(state_rate_hz);
  m.raw_rate_hz = sat_u16(raw_rate_hz);
  double v[SF_MSG_MAX_SIGNALS] = {};
  m.to_values(v);
  // FootCommand_<F> and FootCommand_ALL share one layout.
  return send(leg < 0 ? proto::FootCommand::kIdAll : proto::FootCommand::id(proto::foot_node(leg)), v);
}

bool FootDriver::set_mode(int leg, FootMode mode, int state_rate_hz, int raw_rate_hz) {
  return send_command(leg, proto::Command::kSetMode, mode, state_rate_hz, raw_rate_hz);
}
bool FootDriver::tare(int leg) { return send_command(leg, proto::Command::kTare, FootMode::kIdle, 0, 0); }
bool FootDriver::reboot(int leg) { return send_command(leg, proto::Command::kReboot, FootMode::kIdle, 0, 0); }
bool FootDriver::clear_faults(int leg) {
  return send_command(leg, proto::Command::kClearFaults, FootMode::kIdle, 0, 0);
}

bool FootDriver::send_param(int leg, proto::ParamOp op, uint16_t id, float value) {
  if (leg < 0 || leg >= kNumLegs) return false;
  proto::ParamRequest m;
  m.op = op;
  m.param_id = id;
  m.value = static_cast<double>(value);
  double v[SF_MSG_MAX_SIGNALS] = {};
  m.to_values(v);
  return send(proto::ParamRequest::id(proto::foot_node(leg)), v);
}
bool FootDriver::param_get(int leg, uint16_t param_id) { return send_param(leg, proto::ParamOp::kGet, param_id, 0.0f); }
bool FootDriver::param_set(int leg, uint16_t param_id, float value) {
  return std::isfinite(value) && send_param(leg, proto::ParamOp::kSet, param_id, value);
}
bool FootDriver::param_save(int leg) { return send_param(leg, proto::ParamOp::kSave, 0, 0.0f); }

bool FootDriver::contact_hint(const std::array<ContactHintValue, kNumLegs> &hints) {
  proto::ContactHint m;
  m.hint_lf = hints[0];
  m.hint_rf = hints[1];
  m.hint_lh = hints[2];
  m.hint_rh = hints[3];
  double v[SF_MSG_MAX_SIGNALS] = {};
  m.to_values(v);
  return send(proto::ContactHint::kId, v);
}

bool FootDriver::time_sync(uint64_t host_time_us) {
  proto::TimeSync m;
  m.host_time_us = host_time_us;
  double v[SF_MSG_MAX_SIGNALS] = {};
  m.to_values(v);
  return send(proto::TimeSync::kId, v);
}

}  // namespace sf::host
