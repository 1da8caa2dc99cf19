// Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.
// The protocol's constants for C++: the ID layout, nodes, leg order, physical constants,
// message types and choices. The typed messages are sf/protocol/<type>.hpp; include them
// all with sf/protocol.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "sf/can_frame.hpp"

namespace sf::proto {

inline constexpr uint32_t kNodeBits = 4;
inline constexpr uint32_t kNodeMask = 0xF;
// CAN ID = (type << kNodeBits) | node.
constexpr uint32_t can_id(uint32_t type, uint32_t node) { return (type << kNodeBits) | node; }
constexpr uint32_t id_type(uint32_t id) { return id >> kNodeBits; }
constexpr uint32_t id_node(uint32_t id) { return id & kNodeMask; }

namespace detail {
// A decoded physical value as an unsigned integer, saturated: a 64-bit signal's all-ones
// raw value decodes to exactly 2^64, which a plain cast cannot hold (undefined behaviour).
template <typename T>
constexpr T to_uint(double v) {
  constexpr double kLimit = static_cast<double>(std::numeric_limits<T>::max()) + 1.0;  // 2^bits
  if (!(v > 0.0)) return T{0};
  return v >= kLimit ? std::numeric_limits<T>::max() : static_cast<T>(v);
}
}  // namespace detail

inline constexpr uint32_t kNodeHost = 0;
inline constexpr uint32_t kNodeLf = 1;
inline constexpr uint32_t kNodeRf = 2;
inline constexpr uint32_t kNodeLh = 3;
inline constexpr uint32_t kNodeRh = 4;
inline constexpr uint32_t kNodeAll = 15;
inline constexpr int kNumFeet = 4;
// The feet's names in leg order.
inline constexpr std::array<const char*, kNumFeet> kFeetNames = {"LF", "RF", "LH", "RH"};
// A foot's node from its leg index (leg order LF, RF, LH, RH) and back.
constexpr uint32_t foot_node(int leg) { return static_cast<uint32_t>(leg) + 1; }
constexpr int foot_leg(uint32_t node) { return static_cast<int>(node) - 1; }
constexpr bool is_foot_node(uint32_t node) { return node >= 1 && node < 5; }
// The flags of every frame of the protocol (sf/can_frame.hpp).
inline constexpr uint8_t kFrameFlags = sf::can::kFlagBrs;

inline constexpr double kG = 9.80665;
inline constexpr double kImuAccelLsbPerG = 2048.0;
inline constexpr double kImuGyroLsbPerDps = 16.4;

// Message types (the ID's upper bits) of the per-foot and broadcast messages.
enum class MsgType : uint32_t {
  kTimeSync = 0x01,
  kFootState = 0x02,
  kContactHint = 0x03,
  kRawImu = 0x04,
  kRawAdc = 0x05,
  kHeartbeat = 0x06,
  kFootCommand = 0x07,
  kParamRequest = 0x08,
  kParamReply = 0x09,
  kFwUpdateControl = 0x0A,
  kFwUpdateData = 0x0B,
  kFwUpdateStatus = 0x0C,
  kJointTorqueCmd = 0x21,
  kJointState = 0x22,
};

// Choices (the DBC's value tables).
enum class Contact : uint8_t {
  kSwing = 0,
  kStance = 1,
  kUnknown = 2,
};
inline constexpr int kContactMax = 2;
enum class Hint : uint8_t {
  kNone = 0,
  kSwing = 1,
  kStance = 2,
};
inline constexpr int kHintMax = 2;
enum class NodeId : uint8_t {
  kLf = 1,
  kRf = 2,
  kLh = 3,
  kRh = 4,
};
inline constexpr int kNodeIdMax = 4;
enum class FootMode : uint8_t {
  kIdle = 0,
  kStream = 1,
  kStreamRaw = 2,
};
inline constexpr int kFootModeMax = 2;
enum class Command : uint8_t {
  kNop = 0,
  kSetMode = 1,
  kTare = 2,
  kReboot = 3,
  kClearFaults = 4,
};
inline constexpr int kCommandMax = 4;
enum class CommandStatus : uint8_t {
  kOk = 0,
  kRefusedLoaded = 1,
  kBadArgument = 2,
};
inline constexpr int kCommandStatusMax = 2;
enum class ParamOp : uint8_t {
  kGet = 0,
  kSet = 1,
  kSave = 2,
};
inline constexpr int kParamOpMax = 2;
enum class ParamStatus : uint8_t {
  kOk = 0,
  kUnknownId = 1,
  kOutOfRange = 2,
  kReadOnly = 3,
  kFlashError = 4,
  kRefusedLoaded = 5,
  kBusy = 6,
};
inline constexpr int kParamStatusMax = 6;
enum class FwOp : uint8_t {
  kBegin = 0,
  kCommit = 1,
  kAbort = 2,
  kInstall = 3,
  kConfirm = 4,
};
inline constexpr int kFwOpMax = 4;
enum class FwState : uint8_t {
  kIdle = 0,
  kReceiving = 1,
  kVerified = 2,
  kError = 3,
  kAborted = 4,
  kErasing = 5,
  kInstalling = 6,
};
inline constexpr int kFwStateMax = 6;
enum class FwError : uint8_t {
  kNone = 0,
  kBadOffset = 1,
  kTooLarge = 2,
  kFlash = 3,
  kCrcMismatch = 4,
  kNotStarted = 5,
  kRepeated = 6,
  kWrongBoard = 7,
  kTruncated = 8,
  kNotApplication = 9,
  kDowngrade = 10,
  kImageCrc = 11,
  kUnconfirmed = 12,
};
inline constexpr int kFwErrorMax = 12;
enum class ImagePhase : uint8_t {
  kIdle = 0,
  kInstalling = 1,
  kTrial = 2,
  kConfirmed = 3,
  kReverting = 4,
  kReverted = 5,
  kBootloader = 6,
};
inline constexpr int kImagePhaseMax = 6;
enum class EndReason : uint8_t {
  kComplete = 0,
  kAborted = 1,
};
inline constexpr int kEndReasonMax = 1;
enum class JointMode : uint8_t {
  kTorque = 0,
  kDamping = 1,
};
inline constexpr int kJointModeMax = 1;

}  // namespace sf::proto
