// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
// The protocol for C++ (host, bench): constants, enums, and one typed message per type.
// A message converts to and from the DBC-order value array of sf_frame_decode() and
// sf_frame_encode() (sf/frame.h), which do the E2E, range and rounding work.
#pragma once

#include <array>
#include <cstddef>
#include <tuple>

#include "sf/protocol/base.hpp"
#include "sf/protocol/time_sync.hpp"
#include "sf/protocol/foot_state.hpp"
#include "sf/protocol/contact_hint.hpp"
#include "sf/protocol/raw_imu.hpp"
#include "sf/protocol/raw_adc.hpp"
#include "sf/protocol/heartbeat.hpp"
#include "sf/protocol/foot_command.hpp"
#include "sf/protocol/param_request.hpp"
#include "sf/protocol/param_reply.hpp"
#include "sf/protocol/fw_update_control.hpp"
#include "sf/protocol/fw_update_data.hpp"
#include "sf/protocol/fw_update_status.hpp"
#include "sf/protocol/lockstep_sync.hpp"
#include "sf/protocol/lockstep_done.hpp"
#include "sf/protocol/lockstep_end.hpp"
#include "sf/protocol/joint_torque_cmd.hpp"
#include "sf/protocol/joint_state.hpp"
#include "sf/protocol/base_state_pose.hpp"
#include "sf/protocol/base_state_twist.hpp"
#include "sf/protocol/torso_imu.hpp"

namespace sf::proto {

// Every message type, in the description's order (generic code, tests).
using Messages = std::tuple<TimeSync, FootState, ContactHint, RawImu, RawAdc, Heartbeat, FootCommand, ParamRequest, ParamReply, FwUpdateControl, FwUpdateData, FwUpdateStatus, LockstepSync, LockstepDone, LockstepEnd, JointTorqueCmd, JointState, BaseStatePose, BaseStateTwist, TorsoImu>;

namespace detail {
constexpr bool same_name(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}
}  // namespace detail

// The index of a signal in M::kSignalNames (the value array), or -1: a name the code refers
// to is checked at compile time (static_assert(signal_index<M>("X") >= 0)).
template <typename M>
constexpr int signal_index(const char* name) {
  for (int i = 0; i < M::kSignals; ++i)
    if (detail::same_name(M::kSignalNames[static_cast<std::size_t>(i)], name)) return i;
  return -1;
}

// The names of the signals First .. Last - 1 of M (a run of signals, in DBC order).
template <typename M, int First, int Last>
constexpr std::array<const char*, static_cast<std::size_t>(Last - First)> signal_names() {
  static_assert(0 <= First && First < Last && Last <= M::kSignals, "a run of M's signals");
  std::array<const char*, static_cast<std::size_t>(Last - First)> out{};
  for (int i = First; i < Last; ++i)
    out[static_cast<std::size_t>(i - First)] = M::kSignalNames[static_cast<std::size_t>(i)];
  return out;
}

}  // namespace sf::proto
