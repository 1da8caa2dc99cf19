#include <gtest/gtest.h>

#include "sf/bus/candump.hpp"
#include "sf/bus/sim_bus.hpp"

namespace sf::bus {
namespace {

Frame make(uint32_t id, uint8_t len, uint64_t t_ns, uint8_t fill = 0x5A) {
  Frame f;
  f.id = id;
  f.len = len;
  f.t_ns = t_ns;
  f.data.fill(fill);
  return f;
}

TEST(SimBus, LowestIdWinsArbitrationAndFramesDoNotOverlap) {
  SimBus bus("foot", BitRates{}, 1);
  const int a = bus.attach("a"), b = bus.attach("b"), rx = bus.attach("rx");
  bus.submit(a, make(0x061, 48, 0));
  bus.submit(b, make(0x021, 48, 0));
  bus.advance_to(1'000'000);
  Frame first, second;
  ASSERT_TRUE(bus.receive(rx, first));
  ASSERT_TRUE(bus.receive(rx, second));
  EXPECT_EQ(first.id, 0x021u);
  EXPECT_EQ(second.id, 0x061u);
  EXPECT_EQ(first.t_ns, frame_timing(make(0x021, 48, 0), BitRates{}).duration_ns);
  EXPECT_EQ(second.t_ns, first.t_ns + frame_timing(make(0x061, 48, 0), BitRates{}).duration_ns);
  Frame none;
  EXPECT_FALSE(bus.receive(rx, none));
  // the sender does not receive its own frame, the other node does
  ASSERT_TRUE(bus.receive(a, none));
  EXPECT_EQ(none.id, 0x021u);
}

TEST(SimBus, FrameOnTheWireIsDeliveredOnlyWhenItEnds) {
  SimBus bus("foot", BitRates{}, 1);
  const int tx = bus.attach("tx"), rx = bus.attach("rx");
  bus.submit(tx, make(0x021, 48, 1000));
  const uint64_t end = 1000 + frame_timing(make(0x021, 48, 0), BitRates{}).duration_ns;
  Frame f;
  bus.advance_to(end - 1);
  EXPECT_FALSE(bus.receive(rx, f));
  // a lower ID submitted while the frame is on the wire cannot overtake it
  bus.submit(tx, make(0x001, 8, end - 1));
  bus.advance_to(end);
  ASSERT_TRUE(bus.receive(rx, f));
  EXPECT_EQ(f.id, 0x021u);
  EXPECT_EQ(f.t_ns, end);
}

TEST(SimBus, MeasuredLoadIsBusyTimeOverElapsedTime) {
  SimBus bus("foot", BitRates{}, 1);
  const int tx = bus.attach("tx");
  bus.attach("rx");
  // 4 feet x 400 Hz FootState for one second
  uint64_t busy = 0;
  for (int k = 0; k < 400; ++k)
    for (uint32_t node = 1; node <= 4; ++node) {
      const Frame f = make(0x020 + node, 48, k * 2'500'000ull, static_cast<uint8_t>(k));
      busy += frame_timing(f, BitRates{}).duration_ns;
      bus.submit(tx, f);
    }
  bus.advance_to(1'000'000'000);
  EXPECT_EQ(bus.stats().frames, 1600u);
  EXPECT_EQ(bus.stats().busy_ns, busy);
  EXPECT_NEAR(bus.load(1'000'000'000), static_cast<double>(busy) / 1e9, 1e-12);
  // README budget: 21.98 % with worst-case stuffing; real payloads stuff less
  EXPECT_GT(bus.load(1'000'000'000), 0.18);
  EXPECT_LT(bus.load(1'000'000'000), 0.2198);
}

TEST(SimBus, DropFaultLosesMatchingFramesOnly) {
  SimBus bus("foot", BitRates{}, 7);
  bus.add_fault(Fault{FaultKind::drop, 1.0, 0x021, 0x7FF, 0, UINT64_MAX});
  const int tx = bus.attach("tx"), rx = bus.attach("rx");
  bus.submit(tx, make(0x021, 48, 0));
  bus.submit(tx, make(0x022, 48, 0));
  bus.advance_to(10'000'000);
  Frame f;
  ASSERT_TRUE(bus.receive(rx, f));
  EXPECT_EQ(f.id, 0x022u);
  EXPECT_FALSE(bus.receive(rx, f));
  EXPECT_EQ(bus.stats().dropped, 1u);
  EXPECT_EQ(bus.stats().frames, 2u);  // the dropped frame still took the wire
}

TEST(SimBus, CorruptFaultFlipsExactlyOneBitReproducibly) {
  auto run = [](uint64_t seed) {
    SimBus bus("foot", BitRates{}, seed);
    bus.add_fault(Fault{FaultKind::corrupt, 1.0, 0, 0, 0, UINT64_MAX});
    const int tx = bus.attach("tx"), rx = bus.attach("rx");
    bus.submit(tx, make(0x021, 48, 0, 0x00));
    bus.advance_to(1'000'000);
    Frame f;
    EXPECT_TRUE(bus.receive(rx, f));
    return f;
  };
  const Frame a = run(3), b = run(3);
  int flipped = 0;
  for (int i = 0; i < 48; ++i) flipped += __builtin_popcount(a.data[i]);
  EXPECT_EQ(flipped, 1);
  EXPECT_EQ(a.data, b.data);
}

TEST(SimBus, DelayFaultHoldsFramesAtTheReceiversInOrder) {
  SimBus bus("foot", BitRates{}, 1);
  Fault delay{FaultKind::delay, 1.0, 0x021, 0x7FF, 0, UINT64_MAX};
  delay.delay_ns = 10'000'000;
  bus.add_fault(delay);
  const int tx = bus.attach("tx"), rx = bus.attach("rx");
  bus.submit(tx, make(0x021, 48, 0, 1));
  bus.submit(tx, make(0x022, 48, 0));
  bus.submit(tx, make(0x021, 48, 1'000'000, 2));
  bus.advance_to(5'000'000);
  Frame f;
  ASSERT_TRUE(bus.receive(rx, f));
  EXPECT_EQ(f.id, 0x022u);  // undelayed frames are not held up
  EXPECT_FALSE(bus.receive(rx, f));
  EXPECT_FALSE(bus.idle());
  bus.advance_to(20'000'000);
  ASSERT_TRUE(bus.receive(rx, f));
  EXPECT_EQ(f.data[0], 1);
  EXPECT_GE(f.t_ns, 10'000'000u);
  ASSERT_TRUE(bus.receive(rx, f));
  EXPECT_EQ(f.data[0], 2);
  EXPECT_GE(f.t_ns, 11'000'000u);
  EXPECT_EQ(bus.stats().delayed, 2u);
  EXPECT_TRUE(bus.idle());
}

TEST(SimBus, BusOffLosesEverythingButExemptFramesThenRecovers) {
  SimBus bus("foot", BitRates{}, 1);
  bus.add_fault(Fault{FaultKind::bus_off, 1.0, 0, 0, 1'000'000, 3'000'000});
  bus.exempt_from_faults(0x200);
  bus.add_fault(Fault{FaultKind::drop, 1.0, 0, 0, 0, UINT64_MAX});  // drops all but exempt
  const int tx = bus.attach("tx"), rx = bus.attach("rx");
  bus.submit(tx, make(0x021, 48, 1'500'000));
  bus.submit(tx, make(0x200, 16, 1'500'000));
  bus.advance_to(2'000'000);
  Frame f;
  ASSERT_TRUE(bus.receive(rx, f));
  EXPECT_EQ(f.id, 0x200u);  // the bench's handshake is never faulted
  EXPECT_FALSE(bus.receive(rx, f));
  EXPECT_EQ(bus.stats().bus_off_lost, 1u);
  EXPECT_EQ(bus.stats().dropped, 0u);
}

TEST(SimBus, BusComesBackAfterBusOff) {
  SimBus bus("foot", BitRates{}, 1);
  bus.add_fault(Fault{FaultKind::bus_off, 1.0, 0, 0, 1'000'000, 3'000'000});
  const int tx = bus.attach("tx"), rx = bus.attach("rx");
  bus.submit(tx, make(0x021, 48, 0));
  bus.submit(tx, make(0x022, 48, 2'000'000));
  bus.submit(tx, make(0x023, 48, 3'000'000));
  bus.advance_to(4'000'000);
  Frame f;
  ASSERT_TRUE(bus.receive(rx, f));
  EXPECT_EQ(f.id, 0x021u);
  ASSERT_TRUE(bus.receive(rx, f));
  EXPECT_EQ(f.id, 0x023u);
  EXPECT_FALSE(bus.receive(rx, f));
  EXPECT_EQ(bus.stats().bus_off_lost, 1u);
}

TEST(SimBus, FaultWithACountStopsAfterThatManyFrames) {
  SimBus bus("foot", BitRates{}, 1);
  Fault one{FaultKind::drop, 1.0, 0x021, 0x7FF, 0, UINT64_MAX};
  one.max_frames = 1;
  bus.add_fault(one);
  const int tx = bus.attach("tx"), rx = bus.attach("rx");
  for (int k = 0; k < 3; ++k) bus.submit(tx, make(0x021, 48, k * 1'000'000ull));
  bus.advance_to(10'000'000);
  Frame f;
  int got = 0;
  while (bus.receive(rx, f)) ++got;
  EXPECT_EQ(got, 2);
  EXPECT_EQ(bus.stats().dropped, 1u);
}

TEST(SimBus, RejectsLengthsThatAreNotCanFd) {
  SimBus bus("foot", BitRates{}, 1);
  const int tx = bus.attach("tx");
  EXPECT_THROW(bus.submit(tx, make(0x021, 9, 0)), std::invalid_argument);
}

TEST(Candump, FdLineWithVirtualTimestampAndBrsFlag) {
  Frame f = make(0x021, 8, 1'234'567'890, 0xAB);
  EXPECT_EQ(candump_line(f, "foot_bus"), "(0000000001.234567) foot_bus 021##1ABABABABABABABAB\n");
}

}  // namespace
}  // namespace sf::bus
