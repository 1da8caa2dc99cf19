// The generated names (sf/protocol.hpp, sf/protocol.h) against the build-time message table
// (cantools' view of the generated DBC): every type's kName, its per-foot DBC names and its
// signal names in value-array order, and the compile-time lookups built on them.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>

#include "sf/frame.h"
#include "sf/protocol.h"
#include "sf/protocol.hpp"

namespace {

namespace proto = sf::proto;

// A broadcast or robot-bus type has one fixed kId; a per-foot type id(node) (and maybe kIdAll).
template <typename M, typename = void>
struct HasFixedId : std::false_type {};
template <typename M>
struct HasFixedId<M, std::void_t<decltype(M::kId)>> : std::true_type {};
template <typename M, typename = void>
struct HasAllId : std::false_type {};
template <typename M>
struct HasAllId<M, std::void_t<decltype(M::kIdAll)>> : std::true_type {};

template <typename M>
void expect_table_signals(uint32_t id) {
  const sf_msg_info_t *row = sf_msg_find(id);
  ASSERT_NE(row, nullptr) << M::kName;
  ASSERT_EQ(row->signal_count, static_cast<size_t>(M::kSignals)) << M::kName;
  for (size_t i = 0; i < M::kSignalNames.size(); ++i)
    EXPECT_STREQ(row->signals[i].name, M::kSignalNames[i]) << M::kName << " signal " << i;
}

template <typename M>
void expect_names_match_table() {
  if constexpr (HasFixedId<M>::value) {
    const sf_msg_info_t *row = sf_msg_find(M::kId);
    ASSERT_NE(row, nullptr) << M::kName;
    EXPECT_STREQ(row->name, M::kName);
    expect_table_signals<M>(M::kId);
  } else {
    for (int leg = 0; leg < proto::kNumFeet; ++leg) {
      const uint32_t id = M::id(proto::foot_node(leg));
      const sf_msg_info_t *row = sf_msg_find(id);
      ASSERT_NE(row, nullptr) << M::kName << " leg " << leg;
      EXPECT_STREQ(row->name, M::kFootNames[static_cast<size_t>(leg)]);
      EXPECT_EQ(std::string(row->name), std::string(M::kName) + "_" + proto::kFeetNames[static_cast<size_t>(leg)]);
      expect_table_signals<M>(id);
    }
  }
}

// The DBC messages of M: one, or one per foot (plus the all-feet one).
template <typename M>
size_t dbc_messages() {
  if constexpr (HasFixedId<M>::value) {
    return 1;
  } else {
    return static_cast<size_t>(proto::kNumFeet) + (HasAllId<M>::value ? 1u : 0u);
  }
}

template <typename... M>
size_t expect_all(std::tuple<M...> *) {
  (expect_names_match_table<M>(), ...);
  return (dbc_messages<M>() + ...);
}

TEST(ProtocolNames, EveryTypeNamesItsDbcMessagesAndSignalsInValueOrder) {
  // Every DBC message belongs to one of the types.
  EXPECT_EQ(expect_all(static_cast<proto::Messages *>(nullptr)), static_cast<size_t>(SF_MSG_COUNT));
}

TEST(ProtocolNames, CInitializersMatchTheCppArrays) {
  static const char *const c_signals[] = SF_HEARTBEAT_SIGNAL_NAMES;
  static const char *const c_feet[] = SF_JOINT_STATE_FOOT_NAMES;
  ASSERT_EQ(sizeof c_signals / sizeof c_signals[0], proto::Heartbeat::kSignalNames.size());
  for (size_t i = 0; i < proto::Heartbeat::kSignalNames.size(); ++i)
    EXPECT_STREQ(c_signals[i], proto::Heartbeat::kSignalNames[i]);
  ASSERT_EQ(sizeof c_feet / sizeof c_feet[0], proto::JointState::kFootNames.size());
  for (size_t i = 0; i < proto::JointState::kFootNames.size(); ++i)
    EXPECT_STREQ(c_feet[i], proto::JointState::kFootNames[i]);
  EXPECT_STREQ(SF_TORSO_IMU_NAME, proto::TorsoImu::kName);
}

TEST(ProtocolNames, SignalLookupsAtCompileTime) {
  constexpr int first = proto::signal_index<proto::Heartbeat>("ImuSoleFaults");
  constexpr int last = proto::signal_index<proto::Heartbeat>("Reinits");
  static_assert(first > 1 && last > first, "the counters are Heartbeat signals");
  static_assert(proto::signal_index<proto::Heartbeat>("NoSuchSignal") == -1, "unknown names give -1");
  static_assert(proto::signal_index<proto::Heartbeat>("E2eCounter") == 0, "the value array starts with E2E");
  constexpr auto run = proto::signal_names<proto::Heartbeat, first, last + 1>();
  static_assert(run.size() == static_cast<size_t>(last - first + 1), "one name per signal of the run");
  EXPECT_STREQ(run.front(), "ImuSoleFaults");
  EXPECT_STREQ(run.back(), "Reinits");
  EXPECT_STREQ(proto::kFeetNames[0], "LF");
}

}  // namespace
