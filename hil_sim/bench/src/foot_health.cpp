#include "foot_health.hpp"

#include <algorithm>

#include "sf/frame.h"
#include "sf/protocol.hpp"

namespace sf::bench {

namespace proto = sf::proto;

FootHealth::FootHealth() = default;

void FootHealth::on_frame(int leg, const sf::emu::CanFdFrame &frame) {
  const bool state =
      proto::id_type(frame.id) == proto::FootState::kType && proto::is_foot_node(proto::id_node(frame.id));
  if (!state) return;  // a foot sends only its own FootState
  FootStreamStats &s = legs_[static_cast<size_t>(leg)];
  if (s.state_frames > 0) s.max_gap_ns = std::max(s.max_gap_ns, frame.t_ns - s.last_ns);
  s.last_ns = frame.t_ns;
  ++s.state_frames;
  double v[SF_MSG_MAX_SIGNALS];
  if (sf_frame_decode(nullptr, frame.id, frame.data.data(), frame.len, nullptr, v, nullptr) != SF_FRAME_OK) return;
  const auto m = proto::FootState::from_values(v);
  const bool fault = m.fault_imu_sole || m.fault_imu_shank || m.fault_adc || m.fault_config || m.fault_can;
  const bool invalid = !m.orientation_valid || !m.wrench_valid;
  if (s.healthy_once) {
    s.fault_frames += fault ? 1 : 0;
    s.invalid_frames += invalid ? 1 : 0;
  } else if (!fault && !invalid) {
    s.healthy_once = true;
  }
}

}  // namespace sf::bench
