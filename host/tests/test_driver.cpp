// Foot driver and robot bus over the real bench transport, frames made with the generated
// protocol codecs: decode, E2E rejection, staleness and faults -> invalid, commands.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bench_server.h"
#include "frame_builder.h"
#include "sf/frame.h"
#include "sf/host/foot_driver.h"
#include "sf/host/robot_bus.h"

namespace sf::host {
namespace {

using test::BenchServer;
using test::DriverFixture;
using test::field;
using test::foot_state;
using test::FrameBuilder;

TEST_F(DriverFixture, DecodesFootStateIntoTheRightFoot) {
  deliver(foot_state(3), 0, 1000);  // node 3 = LH = canonical leg 2
  const FootState &f = driver.foot(2);
  ASSERT_TRUE(f.received);
  EXPECT_TRUE(f.valid);
  EXPECT_EQ(f.sample_time_us, 12345u);
  EXPECT_NEAR(f.force_n.z(), 130.0, 0.04);
  EXPECT_NEAR(f.force_n.x(), 4.0, 0.02);
  EXPECT_NEAR(f.torque_nm.y(), 0.5, 0.001);
  EXPECT_NEAR(f.q_w1f.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))), 0.0,
              1e-4);
  EXPECT_EQ(f.contact, FootContact::kStance);
  EXPECT_EQ(f.hint_echo, ContactHintValue::kStance);
  EXPECT_TRUE(f.orientation_usable());
  EXPECT_FALSE(driver.foot(0).received);
  EXPECT_FALSE(driver.foot(0).valid);
}

TEST_F(DriverFixture, CorruptedRepeatedAndMisroutedFramesAreRejected) {
  FrameBuilder b = foot_state(1);
  deliver(b, 0, 1000);
  ASSERT_EQ(driver.foot(0).frames, 1u);
  // Repeated counter.
  deliver(b.set("Force_Z", 500.0), 0, 2000);
  EXPECT_EQ(driver.foot(0).frames, 1u);
  EXPECT_NEAR(driver.foot(0).force_n.z(), 130.0, 0.04);
  EXPECT_EQ(driver.decoder().counters().by_status[SF_FRAME_ERR_REPEATED], 1u);
  // Corrupted payload: CRC fails.
  uint8_t buf[64];
  const int len = b.pack(1, buf);
  buf[20] ^= 0x40;
  server.send_frame(b.id, buf, static_cast<uint8_t>(len));
  CanFrame f;
  ASSERT_EQ(link->receive(f, 1000), RecvStatus::kFrame);
  driver.handle(f, 3000);
  EXPECT_EQ(driver.foot(0).frames, 1u);
  EXPECT_EQ(driver.decoder().counters().by_status[SF_FRAME_ERR_CRC], 1u);
  // A FootState_LF frame sent under RF's ID: the CRC covers the ID.
  const int len2 = b.pack(2, buf);
  server.send_frame(0x022, buf, static_cast<uint8_t>(len2));
  ASSERT_EQ(link->receive(f, 1000), RecvStatus::kFrame);
  driver.handle(f, 4000);
  EXPECT_FALSE(driver.foot(1).received);
  EXPECT_EQ(driver.decoder().counters().by_status[SF_FRAME_ERR_CRC], 2u);
  // Next in-order frame is accepted again.
  deliver(b, 3, 5000);
  EXPECT_EQ(driver.foot(0).frames, 2u);
  EXPECT_NEAR(driver.foot(0).force_n.z(), 500.0, 0.04);
}

TEST_F(DriverFixture, SilentFootTurnsStaleThenRecovers) {
  deliver(foot_state(2), 0, 1000);
  driver.check_validity(8500);
  EXPECT_TRUE(driver.foot(1).valid);
  EXPECT_EQ(driver.foot(1).age_us, 7500u);  // two 400 Hz frames missed: still fresh
  driver.check_validity(9001);              // three missed: stale, within 10 ms of the last frame
  EXPECT_TRUE(driver.foot(1).stale);
  EXPECT_FALSE(driver.foot(1).valid);
  EXPECT_EQ(driver.foot(1).stale_events, 1u);
  deliver(foot_state(2), 1, 22000);
  EXPECT_TRUE(driver.foot(1).valid);
}

TEST_F(DriverFixture, EachFaultSpoilsOnlyTheDataItConcerns) {
  FrameBuilder b = foot_state(4);
  deliver(b.set("Fault_Adc", 1), 0, 1000);
  EXPECT_TRUE(driver.foot(3).faulted);
  EXPECT_TRUE(driver.foot(3).valid);  // fresh: its orientation is still good
  EXPECT_FALSE(driver.foot(3).wrench_usable());
  EXPECT_TRUE(driver.foot(3).orientation_usable());
  deliver(b.set("Fault_Adc", 0).set("Fault_ImuSole", 1), 1, 2000);
  EXPECT_TRUE(driver.foot(3).wrench_usable());
  EXPECT_FALSE(driver.foot(3).orientation_usable());
  deliver(b.set("Fault_ImuSole", 0).set("Fault_Config", 1), 2, 3000);
  EXPECT_FALSE(driver.foot(3).wrench_usable());  // calibration unknown
  deliver(b.set("Fault_Config", 0).set("Fault_Can", 1), 3, 4000);
  EXPECT_TRUE(driver.foot(3).faulted);
  EXPECT_TRUE(driver.foot(3).wrench_usable());  // the frame itself arrived intact
  EXPECT_TRUE(driver.foot(3).orientation_usable());
  EXPECT_EQ(driver.foot(3).fault_mask(), 16u);
  deliver(b.set("Fault_Can", 0).set("Saturated_Fz", 1), 4, 5000);
  EXPECT_FALSE(driver.foot(3).faulted);
  EXPECT_FALSE(driver.foot(3).wrench_usable());  // beyond the F/T range: not a measurement
  EXPECT_TRUE(driver.foot(3).orientation_usable());
}

TEST_F(DriverFixture, HeartbeatAndParamReplyAreKept) {
  FrameBuilder hb(0x061);
  hb.set("FwVersionMajor", 1).set("FwVersionMinor", 2).set("FwVersionPatch", 3).set("NodeId", 1);
  hb.set("Mode", 1).set("Uptime_ms", 5000).set("ConfigValid", 1).set("StateRate_hz", 400);
  deliver(hb, 0, 100);
  EXPECT_TRUE(driver.foot(0).heartbeat_seen);
  EXPECT_EQ(driver.foot(0).fw_minor, 2);
  EXPECT_EQ(driver.foot(0).mode, FootMode::kStream);
  EXPECT_EQ(driver.foot(0).uptime_ms, 5000u);
  EXPECT_EQ(driver.foot(0).state_rate_hz, 400u);
  EXPECT_EQ(driver.foot(0).heartbeats, 1u);
  FrameBuilder reply(0x091);
  reply.set("Op", 0).set("ParamId", 0x0003).set("Value", 0.02).set("Status", 0);
  deliver(reply, 0, 200);
  EXPECT_TRUE(driver.foot(0).param_reply_seen);
  EXPECT_EQ(driver.foot(0).param_id, 0x0003);
  EXPECT_NEAR(driver.foot(0).param_value, 0.02, 1e-7);
}

TEST_F(DriverFixture, CommandsReachTheBusEncoded) {
  canfd_frame k{};
  ASSERT_TRUE(driver.tare(1));
  ASSERT_TRUE(server.recv_frame(k));
  EXPECT_EQ(k.can_id, 0x072u);
  EXPECT_EQ(field(k, "Command"), 2.0);
  ASSERT_TRUE(driver.set_mode(-1, FootMode::kStreamRaw, 400, 250));
  ASSERT_TRUE(server.recv_frame(k));
  EXPECT_EQ(k.can_id, 0x07Fu);
  EXPECT_EQ(field(k, "Command"), 1.0);
  EXPECT_EQ(field(k, "Mode"), 2.0);
  EXPECT_EQ(field(k, "StateRate_hz"), 400.0);
  EXPECT_EQ(field(k, "RawRate_hz"), 250.0);
  ASSERT_TRUE(driver.param_set(3, 0x0010, 42.5f));
  ASSERT_TRUE(server.recv_frame(k));
  EXPECT_EQ(k.can_id, 0x084u);
  EXPECT_EQ(field(k, "Op"), 1.0);
  EXPECT_EQ(field(k, "ParamId"), 16.0);
  EXPECT_FLOAT_EQ(static_cast<float>(field(k, "Value")), 42.5f);
  ASSERT_TRUE(driver.contact_hint(
      {ContactHintValue::kStance, ContactHintValue::kSwing, ContactHintValue::kStance, ContactHintValue::kNone}));
  ASSERT_TRUE(server.recv_frame(k));
  EXPECT_EQ(k.can_id, 0x03Fu);
  EXPECT_EQ(field(k, "Hint_RF"), 1.0);
  EXPECT_EQ(field(k, "Hint_RH"), 0.0);
  ASSERT_TRUE(driver.time_sync(987654321));
  ASSERT_TRUE(server.recv_frame(k));
  EXPECT_EQ(field(k, "HostTime_us"), 987654321.0);
  EXPECT_FALSE(driver.tare(7));  // no such leg
  EXPECT_FALSE(driver.param_set(0, 1, NAN));
}

// A robot bus on the bench transport, with the bench side sending frames (members are
// initialised in order: server, client link, accept, bus).
struct RobotBusFixture : ::testing::Test {
  void send(const FrameBuilder &b, uint8_t counter) {
    uint8_t buf[64];
    const int len = b.pack(counter, buf);
    ASSERT_GT(len, 0);
    server.send_frame(b.id, buf, static_cast<uint8_t>(len));
  }
  BenchServer server{"", "robot_bus.sock"};
  std::unique_ptr<CanLink> link = open_bench(server.path());
  bool accepted = (server.accept_client(), true);
  RobotBus bus{*link};
};

TEST_F(RobotBusFixture, LockstepTickCarriesStateAndCommands) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    FrameBuilder js(0x221 + static_cast<uint32_t>(leg));
    js.set("Tick", 7).set("Position_HAA", 0.1 * leg).set("Position_HFE", 0.6).set("Position_KFE", -1.2);
    js.set("Velocity_KFE", 0.25);
    send(js, 0);
  }
  FrameBuilder pose(0x230);
  pose.set("Tick", 7).set("Position_Z", 0.55).set("Quat_W", 1.0);
  send(pose, 0);
  FrameBuilder twist(0x231);
  twist.set("Tick", 7).set("LinVel_X", 0.1).set("AngVel_Z", -0.2);
  send(twist, 0);
  FrameBuilder imu(0x232);
  imu.set("Tick", 7).set("AngRate_Y", 0.125).set("SpecForce_Z", 9.80665).set("Saturated_Accel", 1);
  send(imu, 0);
  FrameBuilder sync(0x200);
  sync.set("Tick", 7).set("SimTime_us", 17500);
  send(sync, 0);
  LockstepTick t;
  ASSERT_EQ(bus.wait_for_sync(1000, t), BusWait::kSync);
  EXPECT_NEAR(bus.torso_imu().gyro_radps.y(), 0.125, 1e-6);
  EXPECT_NEAR(bus.torso_imu().accel_mps2.z(), 9.80665, 1e-5);
  EXPECT_TRUE(bus.torso_imu().saturated_accel);
  EXPECT_FALSE(bus.torso_imu().saturated_gyro);
  EXPECT_EQ(bus.torso_imu_age_ticks(7), 0u);
  EXPECT_EQ(bus.torso_imu_age_ticks(12), 5u);
  EXPECT_EQ(bus.take_imu_count(), 1u);
  EXPECT_EQ(bus.take_imu_count(), 0u);
  EXPECT_TRUE(bus.base_state_seen());
  EXPECT_EQ(t.tick, 7u);
  EXPECT_EQ(t.sim_time_us, 17500u);
  EXPECT_TRUE(bus.state_complete(7));
  EXPECT_FALSE(bus.state_complete(8));
  EXPECT_EQ(bus.joint_state_age_ticks(7), 0u);
  EXPECT_EQ(bus.base_state_age_ticks(7), 0u);
  const char *oldest = nullptr;
  EXPECT_EQ(bus.joint_state_age_ticks(10, &oldest), 3u);
  EXPECT_STREQ(oldest, "JointState_LF");
  EXPECT_EQ(bus.base_state_age_ticks(9, &oldest), 2u);
  EXPECT_STREQ(oldest, "BaseStatePose");
  EXPECT_NEAR(bus.state().joint_pos_rad[3 * 3 + 0], 0.3, 1e-6);
  EXPECT_NEAR(bus.state().joint_vel_radps[2 * 3 + 2], 0.25, 1e-3);
  EXPECT_NEAR(bus.state().base_pos_w.z(), 0.55, 1e-5);
  EXPECT_NEAR(bus.state().base_angvel_b.z(), -0.2, 1e-3);

  std::array<double, kNumJoints> tau{};
  tau[4] = 12.34;  // RF HFE
  ASSERT_TRUE(bus.send_torques(7, tau, false));
  ASSERT_TRUE(bus.send_done(7));
  canfd_frame k{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    ASSERT_TRUE(server.recv_frame(k));
    EXPECT_EQ(k.can_id, 0x211u + static_cast<uint32_t>(leg));
    EXPECT_EQ(field(k, "Tick"), 7.0);
    EXPECT_EQ(field(k, "Mode"), 0.0);
    if (leg == 1) {
      EXPECT_NEAR(field(k, "Torque_HFE"), 12.34, 0.005);
    }
  }
  ASSERT_TRUE(server.recv_frame(k));
  EXPECT_EQ(k.can_id, 0x201u);
  EXPECT_EQ(field(k, "Tick"), 7.0);
  // Damping mode zeroes the torques and says so.
  ASSERT_TRUE(bus.send_torques(8, tau, true));
  ASSERT_TRUE(server.recv_frame(k));
  EXPECT_EQ(field(k, "Mode"), 1.0);
  EXPECT_EQ(field(k, "Torque_HFE"), 0.0);
}

// Regression (fuzzing, issue 18): the largest SimTime_us decodes to 2^64 as a double, and the
// robot bus converted it with a plain cast (undefined; 0 on x86-64). It saturates instead.
TEST_F(RobotBusFixture, LargestSimTimeIsKept) {
  FrameBuilder sync(0x200);
  sync.set("Tick", 3).set("SimTime_us", 1.8446744073709552e19);  // raw all ones
  send(sync, 0);
  LockstepTick t;
  ASSERT_EQ(bus.wait_for_sync(1000, t), BusWait::kSync);
  EXPECT_EQ(t.tick, 3u);
  EXPECT_EQ(t.sim_time_us, UINT64_MAX);
}

TEST(RobotBus, TimeoutAndClosedAreReported) {
  BenchServer server("", "robot_bus.sock");
  auto link = open_bench(server.path());
  server.accept_client();
  RobotBus bus(*link);
  LockstepTick t;
  EXPECT_EQ(bus.wait_for_sync(10, t), BusWait::kTimeout);
  server.close_client();
  EXPECT_EQ(bus.wait_for_sync(1000, t), BusWait::kClosed);
}

}  // namespace
}  // namespace sf::host
