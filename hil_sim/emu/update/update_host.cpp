#include "update_host.hpp"

#include <cstring>
#include <stdexcept>

#include "sf/protocol.hpp"

extern "C" {
#include "sf/e2e.h"
#include "sf/protocol.h"
}

namespace sf::emu::update {

namespace {
namespace proto = sf::proto;
constexpr uint32_t kNode = static_cast<uint32_t>(proto::NodeId::kLf);
constexpr uint32_t kControl = proto::FwUpdateControl::id(kNode), kData = proto::FwUpdateData::id(kNode),
                   kStatus = proto::FwUpdateStatus::id(kNode), kHeartbeat = proto::Heartbeat::id(kNode);
constexpr int state(proto::FwState s) { return static_cast<int>(s); }
constexpr int phase(proto::ImagePhase p) { return static_cast<int>(p); }
constexpr int kReceiving = state(proto::FwState::kReceiving), kVerified = state(proto::FwState::kVerified),
              kError = state(proto::FwState::kError), kErasing = state(proto::FwState::kErasing),
              kInstalling = state(proto::FwState::kInstalling);
constexpr int kTrial = phase(proto::ImagePhase::kTrial), kConfirmed = phase(proto::ImagePhase::kConfirmed),
              kReverted = phase(proto::ImagePhase::kReverted);
constexpr uint32_t kChunk = SF_FW_UPDATE_DATA_LENGTH_MAX, kWindow = 2;

uint32_t crc32(const std::vector<uint8_t> &data) {
  uint32_t crc = 0xFFFFFFFFu;
  for (uint8_t b : data) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}
}  // namespace

const char *result_name(Result r) {
  switch (r) {
    case Result::ok: return "ok";
    case Result::refused: return "refused";
    case Result::no_answer: return "no_answer";
    case Result::not_up: return "not_up";
  }
  return "?";
}

UpdateHost::UpdateHost(FootMcu &mcu) : mcu_(mcu), t_ns_(mcu.now_ns()) {}

void UpdateHost::receive() {
  CanFdFrame f;
  while (mcu_.pop_tx(f)) {
    double v[SF_MSG_MAX_SIGNALS];
    const sf_msg_info_t *info = nullptr;
    if (sf_frame_decode(&rx_, f.id, f.data.data(), f.len, &info, v, nullptr) != SF_FRAME_OK) continue;
    if (f.id == kHeartbeat) {
      const auto m = proto::Heartbeat::from_values(v);
      hb_.seen = true;
      hb_.version = (static_cast<uint32_t>(m.fw_version_major) << 16) |
                    (static_cast<uint32_t>(m.fw_version_minor) << 8) | m.fw_version_patch;
      hb_.build_id = m.build_id;
      hb_.phase = phase(m.image_phase);
      hb_.t_s = now_s();
      ++hb_seq_;
    } else if (f.id == kStatus) {
      const auto m = proto::FwUpdateStatus::from_values(v);
      st_.state = state(m.state);
      st_.next_offset = m.next_offset;
      st_.error = static_cast<uint32_t>(m.error);
      ++st_.seq;
    }
  }
}

void UpdateHost::step_ms(uint32_t ms) {
  for (uint32_t i = 0; i < ms; ++i) {
    // In lockstep quanta, as the bench runs a foot: its controller hands queued frames to the
    // bus at the end of a quantum (a longer one could see a reset take a frame not yet sent).
    for (int q = 0; q < 10; ++q) {
      t_ns_ += FootMcu::kMaxQuantumNs;
      mcu_.run_until(t_ns_);
    }
    receive();
    if (on_step) on_step(*this);
  }
}

void UpdateHost::send(uint32_t id, const double *values) {
  CanFdFrame f;
  f.id = id;
  f.flags = kCanFdFlagFdf | kCanFdFlagBrs;
  const uint8_t counter = counters_[id]++;
  f.len = static_cast<uint8_t>(sf_frame_encode(id, values, counter, f.data.data(), f.data.size()));
  f.t_ns = t_ns_;
  mcu_.push_rx(f);
}

void UpdateHost::send_chunk(uint32_t offset, const uint8_t *data, uint8_t len) {
  proto::FwUpdateData m;
  m.offset = offset;
  m.length = len;
  double v[SF_MSG_MAX_SIGNALS] = {};
  m.to_values(v);
  CanFdFrame f;
  f.id = kData;
  f.flags = kCanFdFlagFdf | kCanFdFlagBrs;
  const uint8_t counter = counters_[kData]++;
  f.len = static_cast<uint8_t>(sf_frame_encode(kData, v, counter, f.data.data(), f.data.size()));
  std::memcpy(f.data.data() + 8, data, len);  // Data0..5: the bytes as they are
  sf_e2e_protect(kData, f.data.data(), f.len, counter);
  f.t_ns = t_ns_;
  mcu_.push_rx(f);
}

void UpdateHost::control(proto::FwOp op, uint32_t size, uint32_t crc) {
  proto::FwUpdateControl m;
  m.op = op;
  m.image_size = size;
  m.image_crc32 = crc;
  double v[SF_MSG_MAX_SIGNALS] = {};
  m.to_values(v);
  send(kControl, v);
}

void UpdateHost::confirm() { control(proto::FwOp::kConfirm); }

bool UpdateHost::wait_status(double timeout_s, const std::function<bool(const Status &)> &pred) {
  const uint64_t seq = st_.seq;
  for (double end = now_s() + timeout_s; now_s() < end; step_ms()) {
    if (st_.seq != seq && pred(st_)) return true;
  }
  return false;
}

bool UpdateHost::wait_heartbeat(double timeout_s, const std::function<bool(const Heartbeat &)> &pred) {
  const uint64_t seq = hb_seq_;
  for (double end = now_s() + timeout_s; now_s() < end; step_ms()) {
    if (hb_seq_ != seq && pred(hb_)) return true;
  }
  return false;
}

Result UpdateHost::update(const std::vector<uint8_t> &image, uint32_t build_id, bool confirm_new) {
  stage_ = "heartbeat";
  if (!wait_heartbeat(2.0, [](const Heartbeat &) { return true; })) return Result::no_answer;
  if (hb_.phase == kTrial) {  // on trial: confirm it first, or begin is refused
    confirm();
    step_ms(20);
  }
  const uint32_t size = static_cast<uint32_t>(image.size());
  control(proto::FwOp::kBegin, size, crc32(image));
  stage_ = "begin";
  if (!wait_status(size / 2048.0 * 0.03 + 1.0, [](const Status &s) { return s.state != kErasing; }))
    return Result::no_answer;
  if (st_.state != kReceiving) return last_error_ = st_.error, Result::refused;
  stage_ = "transfer";
  uint32_t acked = 0, sent = 0;
  double progress_s = now_s();
  while (acked < size) {
    while (sent < size && sent - acked < kWindow * kChunk) {
      const uint32_t n = std::min(kChunk, size - sent);
      send_chunk(sent, image.data() + sent, static_cast<uint8_t>(n));
      sent += n;
    }
    const uint64_t seq = st_.seq;
    step_ms();
    if (st_.seq != seq) {
      if (st_.state == kError) return last_error_ = st_.error, Result::refused;
      if (st_.state != kReceiving) return Result::no_answer;
      if (st_.next_offset > acked) acked = st_.next_offset, progress_s = now_s();
      if (st_.error == static_cast<uint32_t>(proto::FwError::kBadOffset))
        sent = acked;  // a chunk was lost: from the foot's NextOffset
    }
    if (now_s() - progress_s > 0.2) {
      if (now_s() - progress_s > 1.0) return Result::no_answer;
      sent = acked;
    }
  }
  control(proto::FwOp::kCommit);
  stage_ = "commit";
  if (!wait_status(2.0, [](const Status &s) { return s.state == kVerified || s.state == kError; }))
    return Result::no_answer;
  if (st_.state != kVerified) return last_error_ = st_.error, Result::refused;
  control(proto::FwOp::kInstall);
  stage_ = "install";
  if (!wait_status(1.0, [](const Status &s) { return s.state == kInstalling || s.state == kError; }))
    return Result::no_answer;
  if (st_.state != kInstalling) return last_error_ = st_.error, Result::refused;
  if (!wait_heartbeat(
          30.0, [](const Heartbeat &h) { return h.phase == kTrial || h.phase == kConfirmed || h.phase == kReverted; }))
    return Result::no_answer;
  stage_ = "new image";
  if (hb_.build_id != build_id) return Result::not_up;
  if (!confirm_new) return hb_.phase == kTrial ? Result::ok : Result::not_up;
  if (hb_.phase == kTrial) {
    confirm();
    if (!wait_heartbeat(2.0, [](const Heartbeat &h) { return h.phase == kConfirmed; })) return Result::not_up;
  }
  return Result::ok;
}

}  // namespace sf::emu::update
