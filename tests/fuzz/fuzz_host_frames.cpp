// libFuzzer target: the host's frame handling, the foot driver (FootState, Heartbeat,
// ParamReply of four feet) and the robot bus (LockstepSync, JointState, BaseState), on any
// sequence of frames (format: fuzz_frames.h) delivered through a CanLink as a real link
// delivers them, one 400 Hz tick of host time apart. Foot-bus IDs go to the driver, robot-bus
// IDs (0x200 and up) to the robot bus, which answers a LockstepSync as footd does. Beyond
// "no crash, no sanitizer finding" it asserts that what the controller reads stays sane:
// a foot is valid only when received and fresh, its orientation usable only without a sole-IMU
// fault, its wrench only without an ADC or calibration fault and unsaturated; every
// orientation, force, torque and robot state value is finite.
#include <cmath>
#include <cstring>

#include "fuzz_check.h"
#include "fuzz_frames.h"
#include "sf/host/foot_driver.h"
#include "sf/host/robot_bus.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

namespace {

using sf::host::CanFrame;
using sf::host::RecvStatus;

// A link that delivers the one frame put into it, then reports an empty queue.
class InputLink final : public sf::host::CanLink {
 public:
  void put(const CanFrame &f) {
    pending_ = f;
    has_ = true;
  }
  bool send(const CanFrame &) override {
    ++stats_.tx_frames;
    return true;
  }
  RecvStatus receive(CanFrame &out, int) override {
    if (!has_) return RecvStatus::kTimeout;
    out = pending_;
    has_ = false;
    ++stats_.rx_frames;
    return RecvStatus::kFrame;
  }
  const sf::host::LinkStats &stats() const override { return stats_; }
  std::string describe() const override { return "fuzz-input"; }

 private:
  CanFrame pending_;
  bool has_ = false;
  sf::host::LinkStats stats_;
};

bool finite_quat(const Eigen::Quaterniond &q) { return q.coeffs().allFinite(); }

void check_feet(const sf::host::FootDriver &feet) {
  for (int leg = 0; leg < sf::host::kNumLegs; ++leg) {
    const sf::host::FootState &f = feet.foot(leg);
    SF_FUZZ_REQUIRE(!f.valid || (f.received && !f.stale), "foot %d valid but %s", leg,
                    !f.received ? "never received" : "stale");
    SF_FUZZ_REQUIRE(!f.orientation_usable() || (f.valid && f.orientation_valid && !f.fault_imu_sole),
                    "foot %d orientation usable with a sole-IMU fault or invalid", leg);
    SF_FUZZ_REQUIRE(!f.wrench_usable() || (f.valid && f.wrench_valid && !f.fault_adc && !f.fault_config &&
                                           !f.saturated_fxy && !f.saturated_fz && !f.saturated_torque),
                    "foot %d wrench usable with an ADC/config fault, saturated or invalid", leg);
    SF_FUZZ_REQUIRE(finite_quat(f.q_w1f) && finite_quat(f.q_w1s), "foot %d orientation not finite", leg);
    SF_FUZZ_REQUIRE(f.force_n.allFinite() && f.torque_nm.allFinite(), "foot %d wrench not finite", leg);
    SF_FUZZ_REQUIRE(static_cast<int>(f.contact) <= 2, "foot %d contact %d", leg, static_cast<int>(f.contact));
  }
}

void check_robot(const sf::host::RobotState &s) {
  SF_FUZZ_REQUIRE(s.base_pos_w.allFinite() && finite_quat(s.base_quat_wb) && s.base_linvel_w.allFinite() &&
                      s.base_angvel_b.allFinite(),
                  "base state not finite");
  for (size_t j = 0; j < s.joint_pos_rad.size(); ++j) {
    SF_FUZZ_REQUIRE(std::isfinite(s.joint_pos_rad[j]) && std::isfinite(s.joint_vel_radps[j]),
                    "joint %zu state not finite", j);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static sf_fuzz_reader_t reader;
  sf_fuzz_reader_init(&reader, data, size);
  InputLink foot_link, robot_link;
  sf::host::FootDriver feet(foot_link, sf::host::FootDriverSettings{});
  sf::host::RobotBus robot(robot_link);
  const std::array<double, sf::host::kNumJoints> zero_torques{};
  uint64_t now_us = 0;
  sf_fuzz_frame_t in;
  while (sf_fuzz_next_frame(&reader, &in)) {
    CanFrame f;
    f.id = in.id;
    f.len = in.len;
    f.flags = sf::host::kCanFdFlagBrs;
    std::memcpy(f.data.data(), in.data, in.len);
    now_us += 2500;
    if (f.id >= 0x200) {
      robot_link.put(f);
      sf::host::LockstepTick tick;
      if (robot.wait_for_sync(0, tick) == sf::host::BusWait::kSync) {
        (void)robot.state_complete(tick.tick);
        robot.send_torques(tick.tick, zero_torques, false);
        robot.send_done(tick.tick);
      }
      check_robot(robot.state());
    } else {
      foot_link.put(f);
      feet.drain(now_us);
      feet.time_sync(now_us);
      check_feet(feet);
    }
  }
  return 0;
}
