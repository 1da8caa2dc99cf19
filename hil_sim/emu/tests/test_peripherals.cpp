// Peripheral models on their own, accessed as the core would (offset, size, value).
#include <gtest/gtest.h>

#include <cstring>
#include <deque>

#include "fdcan.hpp"
#include "flash_ctrl.hpp"
#include "iwdg.hpp"
#include "mmio.hpp"
#include "pwr.hpp"
#include "register_access.hpp"
#include "scs.hpp"
#include "spi.hpp"

using namespace sf::emu;

using sf::emu::test::rd;
using sf::emu::test::wr;

namespace {
class EchoSlave : public SpiSlave {
 public:
  void select(uint64_t) override { ++selects; }
  void deselect(uint64_t) override {}
  uint8_t exchange(uint8_t mosi, const SpiLine &line, uint64_t now) override {
    last_mode = line.mode;
    times.push_back(now);
    return static_cast<uint8_t>(~mosi);
  }
  int selects = 0;
  unsigned last_mode = 9;
  std::vector<uint64_t> times;
};
}  // namespace

TEST(SysTick, CountFlagEveryReloadPeriodAndPending) {
  VirtualClock c;
  Scs scs(c, [] {});
  wr(scs, 0x014, 169'999);
  wr(scs, 0x018, 0);
  wr(scs, 0x010, 7);  // ENABLE | TICKINT | CLKSOURCE = core clock
  c.cycles += 169'999;
  EXPECT_FALSE(rd(scs, 0x010) & (1u << 16));
  c.cycles += 1;
  EXPECT_TRUE(rd(scs, 0x010) & (1u << 16));
  EXPECT_FALSE(rd(scs, 0x010) & (1u << 16));  // cleared by the read
  EXPECT_TRUE(rd(scs, 0xD04) & (1u << 26));   // PENDSTSET
  wr(scs, 0xD04, 1u << 25);                   // PENDSTCLR
  EXPECT_FALSE(rd(scs, 0xD04) & (1u << 26));
  EXPECT_EQ(scs.systick().next_interrupt_cycle(), 340'000u);
  c.cycles = 200'000;
  EXPECT_EQ(rd(scs, 0x018), 169'999u - (200'000u - 170'001u));
}

TEST(Scs, SystemResetRequestNeedsTheKey) {
  VirtualClock c;
  int resets = 0;
  Scs scs(c, [&resets] { ++resets; });
  wr(scs, 0xD0C, 0x00000004u);
  EXPECT_EQ(resets, 0);
  wr(scs, 0xD0C, 0x05FA0004u);
  EXPECT_EQ(resets, 1);
  uint32_t v;
  EXPECT_FALSE(scs.read(0xE00, 4, v));  // not a register: the bus reports it
}

TEST(Dwt, CycleCounterRunsWithTrcenaAndCyccntena) {
  VirtualClock c;
  Scs scs(c, [] {});
  Dwt dwt(c, scs);
  scs.on_trace_enable_change([&dwt] { dwt.freeze_count(); });
  wr(dwt, 0x000, rd(dwt, 0x000) | 1u);
  c.cycles += 1000;
  EXPECT_EQ(rd(dwt, 0x004), 0u);  // DEMCR.TRCENA still 0
  wr(scs, 0xDFC, 1u << 24);
  wr(dwt, 0x004, 0);
  c.cycles += 12'345;
  EXPECT_EQ(rd(dwt, 0x004), 12'345u);
  wr(scs, 0xDFC, 0);  // TRCENA off: the counter holds
  c.cycles += 1'000;
  EXPECT_EQ(rd(dwt, 0x004), 12'345u);
  wr(scs, 0xDFC, 1u << 24);
  c.cycles += 5;
  EXPECT_EQ(rd(dwt, 0x004), 12'350u);
}

TEST(Iwdg, ExpiresAfterReloadTimesPrescalerOnLsi) {
  VirtualClock c;
  Iwdg dog(c);
  EXPECT_EQ(dog.expiry_cycle(), UINT64_MAX);
  wr(dog, 0x00, 0xCCCC);
  wr(dog, 0x00, 0x5555);
  wr(dog, 0x04, 3);  // /32: 1 ms per count
  wr(dog, 0x08, 50);
  EXPECT_NE(rd(dog, 0x0C), 0u);  // update in progress
  c.cycles += 170'000;
  EXPECT_EQ(rd(dog, 0x0C), 0u);
  wr(dog, 0x00, 0xAAAA);
  EXPECT_EQ(dog.expiry_cycle(), c.cycles + 51 * 170'000u);
  wr(dog, 0x08, 7);  // locked again after the reload key: ignored
  EXPECT_EQ(rd(dog, 0x08), 50u);
}

TEST(Pwr, BoostModeBeforeTheSwitchWithVosfWhileSettling) {
  VirtualClock clock;
  bool sysclk_high = false;
  Pwr pwr(clock, [&] { return sysclk_high; });
  std::string why;
  EXPECT_EQ(rd(pwr, 0x80), 0x100u);  // R1MODE = 1 at reset: range 1 normal
  EXPECT_EQ(rd(pwr, 0x00), 0x200u);  // VOS = range 1
  EXPECT_FALSE(pwr.boost_ok(&why));
  EXPECT_NE(why.find("R1MODE"), std::string::npos);
  wr(pwr, 0x80, 0);
  EXPECT_EQ(rd(pwr, 0x14), 1u << 10);  // VOSF while the regulator settles
  clock.cycles += Pwr::kSettleCycles;
  EXPECT_EQ(rd(pwr, 0x14), 0u);
  EXPECT_TRUE(pwr.boost_ok(&why)) << why;
  uint32_t v = 0;
  EXPECT_FALSE(pwr.read(0x04, 4, v));  // CR2: not modelled

  pwr.reset();
  sysclk_high = true;  // boost requested only after the switch to 170 MHz: wrong order
  wr(pwr, 0x80, 0);
  EXPECT_FALSE(pwr.boost_ok(&why));
  EXPECT_NE(why.find("after"), std::string::npos);
}

// SPI1 as master in mode 3, 8-bit frames with FRXTH, baud-rate divider 2^(br+1), enabled,
// with an echoing slave selected.
struct SpiRig {
  explicit SpiRig(unsigned br) {
    wr(spi, 0x04, (7u << 8) | (1u << 12));
    wr(spi, 0x00, 3u | (1u << 2) | (br << 3) | (1u << 8) | (1u << 9) | (1u << 6));
  }
  VirtualClock c;
  UnmodelledLog log{false};
  uint32_t pc = 0;
  EchoSlave slave;
  Spi spi{"SPI1", kSpi1Base, c, [this] { return &slave; }, [] { return true; }, log, pc};
};

TEST(Spi, ByteTimeFromBaudRateAndFifoFlags) {
  SpiRig rig(3);  // /16
  VirtualClock &c = rig.c;
  Spi &spi = rig.spi;
  EchoSlave &slave = rig.slave;
  EXPECT_TRUE(spi.write(0x0C, 1, 0x5A));
  const uint32_t busy_sr = rd(spi, 0x08);  // (one read: a second one would wait for the byte)
  EXPECT_TRUE(busy_sr & (1u << 7));        // BSY
  EXPECT_FALSE(busy_sr & 1u);              // no RXNE yet
  c.cycles += 127;
  uint32_t sr = 0;
  spi.advance();
  EXPECT_TRUE(slave.times.empty());
  c.cycles += 1;  // 8 bits * 16 = 128 cycles
  sr = rd(spi, 0x08);
  EXPECT_TRUE(sr & 1u);           // RXNE
  EXPECT_EQ((sr >> 9) & 3u, 1u);  // FRLVL: one byte
  uint32_t v = 0;
  EXPECT_TRUE(spi.read(0x0C, 1, v));
  EXPECT_EQ(v, 0xA5u);
  EXPECT_EQ(slave.last_mode, 3u);
}

TEST(Spi, PollingAnUnchangedStatusStallsToTheNextChange) {
  SpiRig rig(7);  // /256
  VirtualClock &c = rig.c;
  Spi &spi = rig.spi;
  EXPECT_TRUE(spi.write(0x0C, 1, 0x01));
  const uint64_t start = c.cycles;
  rd(spi, 0x08);
  const uint32_t sr = rd(spi, 0x08);  // second identical read: the core waits for the byte
  EXPECT_TRUE(sr & 1u);
  EXPECT_EQ(c.cycles - start, 8u * 256u);
}

TEST(FlashCtrl, UnlockErasePageProgramAndErrors) {
  VirtualClock c;
  std::vector<uint8_t> flash(512 * 1024, 0x00);
  uint32_t changed_at = 0;
  FlashCtrl f(c, flash, [&changed_at](uint32_t a, uint32_t) { changed_at = a; });
  f.store(0x08040000, 4, 1);
  EXPECT_TRUE(rd(f, 0x10) & (1u << 4));  // WRPERR: locked
  wr(f, 0x10, 0xC3FB);
  wr(f, 0x08, 0x45670123u);
  wr(f, 0x08, 0xCDEF89ABu);
  EXPECT_FALSE(rd(f, 0x14) & (1u << 31));
  wr(f, 0x14, (1u << 1) | (1u << 11) | (127u << 3));  // PER, bank 2, page 127 (config page)
  wr(f, 0x14, rd(f, 0x14) | (1u << 16));
  EXPECT_TRUE(rd(f, 0x10) & (1u << 16));  // BSY during the erase
  EXPECT_EQ(changed_at, 0x0807F800u);
  EXPECT_EQ(flash[0x7F800], 0xFF);
  EXPECT_EQ(flash[0x7F7FF], 0x00);  // the page before is untouched
  c.cycles += 170'000 * 25;
  wr(f, 0x14, 1u);  // PG
  f.store(0x0807F800, 4, 0x11223344u);
  f.store(0x0807F804, 4, 0x55667788u);
  c.cycles += 170'000;
  EXPECT_EQ(rd(f, 0x10) & 0xC3FAu, 0u);
  uint32_t w[2];
  std::memcpy(w, flash.data() + 0x7F800, 8);
  EXPECT_EQ(w[0], 0x11223344u);
  EXPECT_EQ(w[1], 0x55667788u);
  f.store(0x0807F800, 4, 0);  // not erased any more
  f.store(0x0807F804, 4, 0);
  EXPECT_TRUE(rd(f, 0x10) & (1u << 3));  // PROGERR
  EXPECT_EQ(flash[0x7F800], 0x44);
  f.store(0x0807F802, 4, 0);
  EXPECT_TRUE(rd(f, 0x10) & (1u << 5));  // PGAERR
}

TEST(FlashCtrl, SpinStallsButABackgroundEraseLetsTheCoreRun) {
  VirtualClock c;
  std::vector<uint8_t> flash(512 * 1024, 0x00);
  FlashCtrl f(c, flash, [](uint32_t, uint32_t) {});
  wr(f, 0x08, 0x45670123u);
  wr(f, 0x08, 0xCDEF89ABu);
  wr(f, 0x14, (1u << 1) | (1u << 11) | (3u << 3));  // PER, bank 2, page 3 (staging)
  wr(f, 0x14, rd(f, 0x14) | (1u << 16));
  const uint64_t start = c.cycles, erase = 170'000ull * 22;
  // Polled once per 1 ms loop pass: BSY each time, no stall, the core's time is its own.
  for (int pass = 1; pass <= 21; ++pass) {
    c.cycles = start + 170'000ull * pass;
    EXPECT_TRUE(rd(f, 0x10) & (1u << 16)) << pass;
    EXPECT_EQ(c.cycles, start + 170'000ull * pass);
  }
  c.cycles = start + erase;
  EXPECT_FALSE(rd(f, 0x10) & (1u << 16));
  EXPECT_EQ(f.stalls(), 0u);
  // A spin (reads a few cycles apart) waits the operation out at once.
  wr(f, 0x14, (1u << 1) | (1u << 11) | (4u << 3));
  wr(f, 0x14, rd(f, 0x14) | (1u << 16));
  const uint64_t spin_start = c.cycles;
  rd(f, 0x10);
  c.cycles += 10;
  EXPECT_FALSE(rd(f, 0x10) & (1u << 16));
  EXPECT_EQ(c.cycles, spin_start + erase);
  EXPECT_EQ(f.stalls(), 1u);
}

TEST(FlashCtrl, PowerCutLeavesTheRunningOperationUndefinedAndTheRestIntact) {
  VirtualClock c;
  std::vector<uint8_t> flash(512 * 1024, 0x00);
  FlashCtrl f(c, flash, [](uint32_t, uint32_t) {});
  wr(f, 0x08, 0x45670123u);
  wr(f, 0x08, 0xCDEF89ABu);
  EXPECT_FALSE(f.power_cut(1));                     // nothing runs: nothing changes
  wr(f, 0x14, (1u << 1) | (1u << 11) | (5u << 3));  // erase bank 2 page 5
  wr(f, 0x14, rd(f, 0x14) | (1u << 16));
  c.cycles += 170'000 * 10;  // halfway through the 22 ms
  const std::vector<uint8_t> before = flash;
  EXPECT_TRUE(f.power_cut(7));
  const uint32_t page = 0x40000 + 5 * 2048;
  int erased = 0, zero = 0;
  for (uint32_t i = page; i < page + 2048; ++i) {
    erased += flash[i] == 0xFF;
    zero += flash[i] == 0x00;
  }
  EXPECT_LT(erased, 64);  // neither erased nor as it was: undefined
  EXPECT_LT(zero, 64);
  EXPECT_TRUE(std::equal(flash.begin(), flash.begin() + page, before.begin()));
  EXPECT_TRUE(std::equal(flash.begin() + page + 2048, flash.end(), before.begin() + page + 2048));
  EXPECT_FALSE(rd(f, 0x10) & (1u << 16));  // the operation is gone with the power
  // Same seed, same bytes; the cut armed at the 2nd operation fires when it starts.
  std::vector<uint8_t> flash2(512 * 1024, 0x00);
  VirtualClock c2;
  FlashCtrl g(c2, flash2, [](uint32_t, uint32_t) {});
  wr(g, 0x08, 0x45670123u);
  wr(g, 0x08, 0xCDEF89ABu);
  int hooks = 0;
  g.cut_at_operation(2, [&hooks] { ++hooks; });
  wr(g, 0x14, (1u << 1) | (1u << 11) | (5u << 3));
  wr(g, 0x14, rd(g, 0x14) | (1u << 16));
  EXPECT_EQ(hooks, 0);
  c2.cycles += 170'000 * 25;
  wr(g, 0x14, 1u);  // PG: the 2nd operation is the double word at the page's start
  g.store(0x08040000 + page - 0x40000, 4, 0x11111111u);
  g.store(0x08040004 + page - 0x40000, 4, 0x22222222u);
  EXPECT_EQ(hooks, 1);
  EXPECT_TRUE(g.power_cut(3));
  uint32_t w[2];
  std::memcpy(w, flash2.data() + page, 8);
  EXPECT_FALSE(w[0] == 0x11111111u && w[1] == 0x22222222u);
  EXPECT_EQ(flash2[page + 8], 0xFF);  // the next double word: still erased
  EXPECT_EQ(g.cuts_in_operation(), 1u);
}

namespace {
CanFdFrame frame(uint32_t id, uint8_t len, uint64_t t_ns) {
  CanFdFrame f;
  f.id = id;
  f.len = len;
  f.flags = kCanFdFlagFdf | kCanFdFlagBrs;
  for (uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<uint8_t>(id + i);
  f.t_ns = t_ns;
  return f;
}
void can_online(FdCan &can, FdCanRam &ram) {
  wr(can, 0x18, 1);
  wr(can, 0x18, 3);
  wr(can, 0x18, 3 | (1u << 8) | (1u << 9));
  wr(can, 0x1C, 0x42008621u);
  wr(can, 0x0C, 0x00801A55u);
  // filter 0: classic mask, FIFO 0, node 1 (id & 0x00F == 1); filter 1: broadcast 0xF
  wr(ram, 0x000, (2u << 30) | (1u << 27) | (0x001u << 16) | 0x00Fu);
  wr(ram, 0x004, (2u << 30) | (1u << 27) | (0x00Fu << 16) | 0x00Fu);
  wr(can, 0x80, (2u << 16) | (2u << 4) | (2u << 2) | 3u);
  wr(can, 0x18, (1u << 8) | (1u << 9));
}
}  // namespace

TEST(FdCan, BitTimingFromBoardRegisters) {
  VirtualClock c;
  FdCanRam ram;
  FdCan can(c, ram);
  can_online(can, ram);
  EXPECT_NEAR(can.nominal_bitrate(), 1.0e6, 1.0);
  EXPECT_NEAR(can.data_bitrate(), 5.0e6, 1.0);
  wr(can, 0x1C, 0);  // protected: INIT is 0, so the write has no effect
  EXPECT_EQ(rd(can, 0x1C), 0x42008621u);
}

TEST(FdCan, FiltersFifoFillAndMessageLost) {
  VirtualClock c;
  FdCanRam ram;
  FdCan can(c, ram);
  can_online(can, ram);
  can.push_rx(frame(0x071, 8, 1000));   // FootCommand_LF: accepted
  can.push_rx(frame(0x072, 8, 2000));   // FootCommand_RF: rejected by the filters
  can.push_rx(frame(0x07F, 12, 3000));  // broadcast: accepted
  c.cycles = ns_to_cycles(5000);
  can.advance();
  EXPECT_EQ(rd(can, 0x90) & 0xFu, 2u);
  EXPECT_EQ(can.rx_rejected, 1u);
  EXPECT_EQ((rd(ram, 0x0B0) >> 18) & 0x7FFu, 0x071u);
  EXPECT_EQ((rd(ram, 0x0B4) >> 16) & 0xFu, 8u);       // DLC
  EXPECT_EQ((rd(ram, 0x0B4 + 72) >> 16) & 0xFu, 9u);  // 12 bytes: DLC 9
  EXPECT_EQ(rd(ram, 0x0B8) & 0xFFu, 0x71u);
  for (int i = 0; i < 3; ++i) can.push_rx(frame(0x031 + 0x10 * i, 8, 6000 + i));  // id & 0xF == 1
  c.cycles = ns_to_cycles(10000);
  can.advance();
  const uint32_t s = rd(can, 0x90);
  EXPECT_EQ(s & 0xFu, 3u);
  EXPECT_TRUE(s & (1u << 24));  // full
  EXPECT_TRUE(s & (1u << 25));  // message lost
  EXPECT_EQ(can.rx_lost, 2u);
  wr(can, 0x94, (s >> 8) & 3u);  // acknowledge one element
  EXPECT_EQ(rd(can, 0x90) & 0xFu, 2u);
  wr(can, 0x50, 1u << 2);  // clear IR.RF0L
  EXPECT_FALSE(rd(can, 0x90) & (1u << 25));
}

TEST(FdCan, TransmitFifoLeavesAfterWireTime) {
  VirtualClock c;
  FdCanRam ram;
  FdCan can(c, ram);
  can_online(can, ram);
  const uint32_t put = (rd(can, 0xC4) >> 16) & 3u;
  const uint32_t el = 0x278 + put * 72;
  wr(ram, el, 0x021u << 18);
  wr(ram, el + 4, (14u << 16) | (1u << 21) | (1u << 20));  // 48 bytes, FD, BRS
  for (uint32_t i = 0; i < 48; i += 4) wr(ram, el + 8 + i, 0x03020100u + 0x04040404u * (i / 4));
  wr(can, 0xCC, 1u << put);
  EXPECT_EQ(rd(can, 0xC4) & 7u, 2u);  // one buffer pending
  can.advance();
  EXPECT_TRUE(can.tx_out.empty());  // still on the wire
  c.cycles += 170 * 200;            // 200 us: enough for a 48-byte FD frame at 1/5 Mbit/s
  can.advance();
  ASSERT_EQ(can.tx_out.size(), 1u);
  EXPECT_EQ(can.tx_out[0].id, 0x021u);
  EXPECT_EQ(can.tx_out[0].len, 48);
  EXPECT_EQ(can.tx_out[0].flags, kCanFdFlagFdf | kCanFdFlagBrs);
  EXPECT_EQ(can.tx_out[0].data[5], 5);
  EXPECT_GT(can.tx_out[0].t_ns, 90'000u);  // ~ 20 bits at 1 Mbit/s + ~430 bits at 5 Mbit/s
  EXPECT_LT(can.tx_out[0].t_ns, 140'000u);
  EXPECT_EQ(rd(can, 0xC4) & 7u, 3u);
  EXPECT_TRUE(rd(can, 0xD4) & (1u << put));  // TXBTO
}

TEST(MmioBus, UnmodelledAccessIsReportedWithAddress) {
  UnmodelledLog log(false);
  UnmodelledAccess a{0x40013020, 0x08000123, 0, 4, false};
  log.report(a, "SPI1");
  log.report(a, "SPI1");
  EXPECT_EQ(log.count(), 2u);
  ASSERT_EQ(log.distinct().size(), 1u);
  EXPECT_EQ(log.distinct()[0].address, 0x40013020u);
  EXPECT_EQ(log.distinct()[0].pc, 0x08000123u);
  EXPECT_STREQ(log.distinct()[0].peripheral, "SPI1");
}
