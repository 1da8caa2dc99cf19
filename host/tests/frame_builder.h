// Test helpers for the foot driver and what sits on it: frames built by signal name with
// the generated codecs, a driver on the real bench transport, and a decoder of what the
// driver sent, as a foot would read it.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "bench_server.h"
#include "sf/frame.h"
#include "sf/host/foot_driver.h"

namespace sf::host::test {

// Physical values by signal name for one message, packed with sf_frame_encode.
struct FrameBuilder {
  explicit FrameBuilder(uint32_t frame_id) : id(frame_id), info(sf_msg_find(frame_id)) { EXPECT_NE(info, nullptr); }
  FrameBuilder &set(const char *name, double value) {
    for (int i = 0; i < info->signal_count; ++i) {
      if (std::strcmp(info->signals[i].name, name) == 0) {
        values[i] = value;
        return *this;
      }
    }
    ADD_FAILURE() << "no signal " << name;
    return *this;
  }
  int pack(uint8_t counter, uint8_t *out) const { return sf_frame_encode(id, values, counter, out, 64); }
  uint32_t id;
  const sf_msg_info_t *info;
  double values[SF_MSG_MAX_SIGNALS] = {};
};

inline FrameBuilder foot_state(int node) {
  FrameBuilder b(0x020 + static_cast<uint32_t>(node));
  const double half = std::sqrt(0.5);
  b.set("SampleTime_us", 12345).set("SoleQuat_W", half).set("SoleQuat_Z", half);  // 90 deg yaw
  b.set("ShankQuat_W", 1.0).set("Force_Z", 130.0).set("Force_X", 4.0).set("Torque_Y", 0.5);
  b.set("Contact", 1).set("ContactHint", 2).set("OrientationValid", 1).set("ShankValid", 1);
  b.set("WrenchValid", 1);
  return b;
}

struct DriverFixture : ::testing::Test {
  DriverFixture() : link(open_bench(server.path())), driver(*link, FootDriverSettings{}) { server.accept_client(); }
  void deliver(const FrameBuilder &b, uint8_t counter, uint64_t now_us) {
    uint8_t buf[64];
    const int len = b.pack(counter, buf);
    ASSERT_GT(len, 0);
    server.send_frame(b.id, buf, static_cast<uint8_t>(len));
    CanFrame f;
    ASSERT_EQ(link->receive(f, 1000), RecvStatus::kFrame);
    driver.handle(f, now_us);
  }
  BenchServer server;
  std::unique_ptr<CanLink> link;
  FootDriver driver;
};

// Decodes what the driver sent, as the foot would.
inline double field(const canfd_frame &k, const char *name) {
  const sf_msg_info_t *info = nullptr;
  double v[SF_MSG_MAX_SIGNALS];
  EXPECT_EQ(sf_frame_decode(nullptr, k.can_id, k.data, k.len, &info, v, nullptr), SF_FRAME_OK);
  for (int i = 0; info && i < info->signal_count; ++i) {
    if (std::strcmp(info->signals[i].name, name) == 0) return v[i];
  }
  ADD_FAILURE() << "no signal " << name;
  return std::nan("");
}

}  // namespace sf::host::test
