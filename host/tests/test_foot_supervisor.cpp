// Foot supervision over the real bench transport: every transition is an event with its
// reason, and a foot in the wrong mode, rebooted or silent is commanded again (rate-limited).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frame_builder.h"
#include "sf/host/foot_supervisor.h"

namespace sf::host {
namespace {

using test::field;
using test::foot_state;
using test::FrameBuilder;

struct Recorder : FootEventSink {
  void on_foot_event(const FootEvent &e) override { events.push_back(e); }
  std::vector<FootEvent> events;
};

struct SupervisorFixture : test::DriverFixture {
  SupervisorFixture() : supervisor(driver, FootSupervisorSettings{}, &recorder) {}
  FrameBuilder heartbeat(int node, FootMode mode, int rate_hz, uint32_t uptime_ms) {
    FrameBuilder hb(0x060 + static_cast<uint32_t>(node));
    hb.set("NodeId", node).set("Mode", static_cast<double>(mode)).set("StateRate_hz", rate_hz);
    hb.set("Uptime_ms", uptime_ms).set("ConfigValid", 1);
    return hb;
  }
  // The frames the driver sent to one ID (0: any) since the last call. (Feet never heard
  // get their own "never heard" commands in these tests.)
  std::vector<canfd_frame> sent(uint32_t id = 0) {
    std::vector<canfd_frame> out;
    canfd_frame k;
    while (server.recv_frame(k, 0)) {
      if (id == 0 || k.can_id == id) out.push_back(k);
    }
    return out;
  }
  int count(FootEventKind kind, int leg) const {
    int n = 0;
    for (const FootEvent &e : recorder.events) n += e.kind == kind && e.leg == leg;
    return n;
  }
  // The reason of the latest event of that kind for that leg.
  std::string last(FootEventKind kind, int leg) const {
    for (auto e = recorder.events.rbegin(); e != recorder.events.rend(); ++e) {
      if (e->kind == kind && e->leg == leg) return e->reason;
    }
    return "(none)";
  }
  Recorder recorder;
  FootSupervisor supervisor;
};

TEST_F(SupervisorFixture, WrongModeInHeartbeatIsRecommandedOncePerPeriod) {
  deliver(heartbeat(2, FootMode::kIdle, 400, 1000), 0, 1000);  // RF: idle
  supervisor.update(1000);
  std::vector<canfd_frame> k = sent(0x072);
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].can_id, 0x072u);  // FootCommand_RF
  EXPECT_EQ(field(k[0], "Command"), 1.0);
  EXPECT_EQ(field(k[0], "Mode"), 1.0);
  EXPECT_EQ(field(k[0], "StateRate_hz"), 400.0);
  ASSERT_EQ(count(FootEventKind::kRecommanded, 1), 1);
  EXPECT_NE(last(FootEventKind::kRecommanded, 1).find("Heartbeat shows idle at 400 Hz"), std::string::npos);
  // Still wrong 50 ms later: not yet (100 ms between commands).
  deliver(heartbeat(2, FootMode::kIdle, 400, 1050), 1, 51000);
  supervisor.update(51000);
  EXPECT_TRUE(sent(0x072).empty());
  deliver(heartbeat(2, FootMode::kIdle, 400, 1110), 2, 111000);
  supervisor.update(111000);
  EXPECT_EQ(sent(0x072).size(), 1u);
  // Right mode but the wrong rate (the configured rate never took effect) counts too.
  deliver(heartbeat(2, FootMode::kStream, 100, 1220), 3, 221000);
  supervisor.update(221000);
  EXPECT_EQ(sent(0x072).size(), 1u);
  EXPECT_EQ(count(FootEventKind::kRecommanded, 1), 3);
  // Right mode and rate, and streaming: nothing more.
  deliver(foot_state(2), 0, 331000);
  deliver(heartbeat(2, FootMode::kStream, 400, 1330), 4, 331000);
  supervisor.update(331000);
  EXPECT_TRUE(sent(0x072).empty());
}

TEST_F(SupervisorFixture, UptimeGoingBackIsAReboot) {
  deliver(heartbeat(1, FootMode::kStream, 400, 5000), 0, 1000);
  supervisor.update(1000);
  deliver(heartbeat(1, FootMode::kStream, 400, 40), 1, 2000);
  supervisor.update(2000);
  ASSERT_EQ(count(FootEventKind::kRebooted, 0), 1);
  EXPECT_NE(last(FootEventKind::kRebooted, 0).find("from 5000 to 40 ms"), std::string::npos);
  EXPECT_EQ(supervisor.counters(0).reboots, 1u);
}

TEST_F(SupervisorFixture, RisingFootCountersAreReportedAtMostOnceASecond) {
  deliver(heartbeat(1, FootMode::kStream, 400, 1000).set("AdcCrcErrors", 2), 0, 1000);
  supervisor.update(1000);
  EXPECT_EQ(count(FootEventKind::kCounters, 0), 0);  // what it had before we listened: no event
  deliver(heartbeat(1, FootMode::kStream, 400, 1100).set("AdcCrcErrors", 5).set("CanRxLost", 1), 1, 101000);
  supervisor.update(101000);
  ASSERT_EQ(count(FootEventKind::kCounters, 0), 1);
  EXPECT_EQ(last(FootEventKind::kCounters, 0), "AdcCrcErrors +3, CanRxLost +1");
  deliver(heartbeat(1, FootMode::kStream, 400, 1200).set("AdcCrcErrors", 6).set("CanRxLost", 1), 2, 201000);
  supervisor.update(201000);
  EXPECT_EQ(count(FootEventKind::kCounters, 0), 1);  // held back: less than a second
  deliver(heartbeat(1, FootMode::kStream, 400, 2200).set("AdcCrcErrors", 6).set("CanRxLost", 1), 3, 1101000);
  supervisor.update(1101000);
  ASSERT_EQ(count(FootEventKind::kCounters, 0), 2);
  EXPECT_EQ(last(FootEventKind::kCounters, 0), "AdcCrcErrors +1");
}

TEST_F(SupervisorFixture, SilentFootIsStaleThenRecoveredAndRecommanded) {
  deliver(foot_state(3), 0, 1000);
  supervisor.update(1000);
  driver.check_validity(9500);
  supervisor.update(9500);
  ASSERT_EQ(count(FootEventKind::kStale, 2), 1);
  EXPECT_TRUE(sent(0x073).empty());  // a short gap: no command
  driver.check_validity(61000);
  supervisor.update(61000);  // 60 ms silent: re-commanded
  ASSERT_EQ(count(FootEventKind::kRecommanded, 2), 1);
  EXPECT_EQ(last(FootEventKind::kRecommanded, 2), "no FootState for 60 ms; want stream at 400 Hz");
  EXPECT_EQ(sent(0x073).size(), 1u);
  deliver(foot_state(3), 1, 62500);
  supervisor.update(62500);
  EXPECT_EQ(count(FootEventKind::kRecovered, 2), 1);
  EXPECT_EQ(count(FootEventKind::kStale, 2), 1);
}

TEST_F(SupervisorFixture, NeverHeardFootIsCommandedButNotStaleEvent) {
  supervisor.command_all(0);
  ASSERT_EQ(sent().size(), 1u);  // FootCommand_ALL
  driver.check_validity(60000);
  supervisor.update(60000);
  // Four feet never heard, 60 ms after the first command (< 100 ms): nothing yet.
  EXPECT_TRUE(sent().empty());
  driver.check_validity(100000);
  supervisor.update(100000);
  EXPECT_EQ(sent().size(), 4u);
  EXPECT_EQ(count(FootEventKind::kRecommanded, 0), 1);
  EXPECT_EQ(last(FootEventKind::kRecommanded, 3), "never heard; want stream at 400 Hz");
  EXPECT_EQ(supervisor.totals().stale, 0u);
}

TEST_F(SupervisorFixture, BringUpFlagsAreNotFaultEvents) {
  FrameBuilder b = foot_state(1);
  deliver(b.set("Fault_ImuSole", 1).set("Fault_Adc", 1), 0, 1000);  // still bringing up
  supervisor.update(1000);
  deliver(b.set("Fault_Adc", 0), 1, 3500);
  supervisor.update(3500);
  EXPECT_EQ(supervisor.counters(0).faults, 0u);
  EXPECT_EQ(supervisor.counters(0).faults_cleared, 0u);
  // Never fault-free: after the bring-up time it is a fault like any other.
  uint8_t c = 2;
  for (uint64_t t = 6000; t <= 1'001'000; t += 2500) {
    deliver(b, c++, t);
    supervisor.update(t);
  }
  EXPECT_EQ(count(FootEventKind::kFault, 0), 1);
  EXPECT_EQ(last(FootEventKind::kFault, 0), "Fault_ImuSole");
}

TEST_F(SupervisorFixture, FaultsAreEventsAndAStandingFaultGetsClearFaults) {
  FrameBuilder b = foot_state(4);
  deliver(b, 0, 500);  // healthy once
  supervisor.update(500);
  deliver(b.set("Fault_Adc", 1), 1, 1000);
  supervisor.update(1000);
  ASSERT_EQ(count(FootEventKind::kFault, 3), 1);
  EXPECT_EQ(last(FootEventKind::kFault, 3), "Fault_Adc");
  uint8_t c = 2;
  for (uint64_t t = 3500; t <= 501000; t += 2500) {
    deliver(b, c++, t);
    supervisor.update(t);
  }
  std::vector<canfd_frame> k = sent(0x074);
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].can_id, 0x074u);
  EXPECT_EQ(field(k[0], "Command"), 4.0);  // clear faults
  EXPECT_EQ(count(FootEventKind::kClearFaults, 3), 1);
  deliver(b.set("Fault_Adc", 0), c++, 503500);
  supervisor.update(503500);
  EXPECT_EQ(count(FootEventKind::kFaultCleared, 3), 1);
  EXPECT_EQ(last(FootEventKind::kFaultCleared, 3), "Fault_Adc");
  EXPECT_EQ(last(FootEventKind::kClearFaults, 3), "Fault_Adc up for 500 ms");
}

}  // namespace
}  // namespace sf::host
