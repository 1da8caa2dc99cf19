// DMA1 + DMAMUX1 serving SPI1/SPI2 requests, accessed as the core would (offset, value):
// transfers with a scripted slave and their timing, flags, interrupt lines in the NVIC,
// errors and what is reported as unmodelled.
#include <gtest/gtest.h>

#include <vector>

#include "board.hpp"
#include "dma.hpp"
#include "dmamux.hpp"
#include "core.hpp"
#include "register_access.hpp"
#include "scs.hpp"
#include "spi.hpp"

using namespace sf::emu;
using sf::emu::test::rd;
using sf::emu::test::wr;

namespace {
constexpr uint32_t kIsr = 0x00, kIfcr = 0x04;
uint32_t ccr(unsigned ch) { return 0x08 + 0x14 * (ch - 1); }  // channel 1..8
uint32_t cndtr(unsigned ch) { return ccr(ch) + 4; }
uint32_t cpar(unsigned ch) { return ccr(ch) + 8; }
uint32_t cmar(unsigned ch) { return ccr(ch) + 12; }
constexpr uint32_t kEn = 1, kTcie = 2, kHtie = 4, kTeie = 8, kDir = 16, kCirc = 32, kMinc = 128;
uint32_t gif(unsigned ch) { return 1u << (4 * (ch - 1)); }
uint32_t tcif(unsigned ch) { return 2u << (4 * (ch - 1)); }
uint32_t htif(unsigned ch) { return 4u << (4 * (ch - 1)); }
uint32_t teif(unsigned ch) { return 8u << (4 * (ch - 1)); }
constexpr uint32_t kSpiDr = 0x0C;
constexpr uint32_t kRxdmaen = 1, kTxdmaen = 2, kCr2Base = (7u << 8) | (1u << 12);  // 8 bits, FRXTH
constexpr uint32_t kTxInFlash = kFlashBase + 0x1000, kRxInSram = kSramBase + 0x200;
constexpr uint64_t kByteCycles = 128;  // BR = 3: PCLK / 16, 8 bits

// A slave that answers a script and records what it saw and when.
class ScriptedSlave : public SpiSlave {
 public:
  void select(uint64_t) override {}
  void deselect(uint64_t) override {}
  uint8_t exchange(uint8_t mosi, const SpiLine &, uint64_t now) override {
    mosi_seen.push_back(mosi);
    times.push_back(now);
    return static_cast<uint8_t>(0xA0 + times.size());
  }
  std::vector<uint8_t> mosi_seen;
  std::vector<uint64_t> times;
};

// SPI1, SPI2, DMAMUX1, DMA1 and the NVIC wired as board.cpp wires them.
struct Rig {
  VirtualClock clock;
  UnmodelledLog log{false};
  uint32_t pc = 0x08000100;
  ScriptedSlave slave1, slave2;
  std::vector<uint8_t> flash = std::vector<uint8_t>(kFlashSize, 0xFF);
  std::vector<uint8_t> sram = std::vector<uint8_t>(kSramSize, 0);
  Scs scs{clock, [] {}};
  Spi spi1{"SPI1", kSpi1Base, clock, [this] { return &slave1; }, [] { return true; }, log, pc};
  Spi spi2{"SPI2", kSpi2Base, clock, [this] { return &slave2; }, [] { return true; }, log, pc};
  DmaMux mux{log, pc, [this] { serve(); }};
  Dma dma{clock, mux, log, pc,
          Dma::Hooks{[this] { sync(); }, [this] { serve(); }, [this](unsigned irq) { scs.set_irq_pending(irq); },
                     [this] {
                       sync();
                       return std::min(spi1.next_dma_event(), spi2.next_dma_event());
                     },
                     [] { return true; }}};

  Rig() {
    spi1.set_dma(&dma, kReqSpi1Rx, kReqSpi1Tx);
    spi2.set_dma(&dma, kReqSpi2Rx, kReqSpi2Tx);
    dma.set_memory(&flash, &sram);
    scs.set_irq_lines([this](unsigned word) {
      sync();
      return dma.lines(word);
    });
    for (int i = 0; i < 15; ++i) flash[kTxInFlash - kFlashBase + i] = static_cast<uint8_t>(0x10 + i);
    for (Spi *s : {&spi1, &spi2}) {
      wr(*s, 0x04, kCr2Base);
      wr(*s, 0x00, 3u | (1u << 2) | (3u << 3) | (1u << 8) | (1u << 9) | (1u << 6));  // master, /16, SPE
    }
  }
  void sync() {
    if (spi1.dma_requests_enabled()) spi1.advance();
    if (spi2.dma_requests_enabled()) spi2.advance();
  }
  void serve() {
    sync();
    spi1.serve_dma();
    spi2.serve_dma();
  }
  // DMA channel `ch` on DMAMUX request `request`: n 8-bit items, memory incremented.
  void channel(unsigned ch, unsigned request, uint32_t periph, uint32_t memory, uint32_t n, uint32_t flags) {
    wr(mux, 4 * (ch - 1), request);
    wr(dma, cpar(ch), periph);
    wr(dma, cmar(ch), memory);
    wr(dma, cndtr(ch), n);
    wr(dma, ccr(ch), flags | kMinc | kEn);
  }
  // RM0440 SPI + DMA start: RXDMAEN, both channels, then TXDMAEN (returns that cycle).
  uint64_t start_spi1(uint32_t n, uint32_t rx_flags, uint32_t tx_source = kTxInFlash) {
    wr(spi1, 0x04, kCr2Base | kRxdmaen);
    channel(1, kReqSpi1Rx, kSpi1Base + kSpiDr, kRxInSram, n, rx_flags);
    channel(2, kReqSpi1Tx, kSpi1Base + kSpiDr, tx_source, n, kDir);
    wr(spi1, 0x04, kCr2Base | kRxdmaen | kTxdmaen);
    return clock.cycles;
  }
  uint32_t isr() {
    rd(dma, cndtr(8));  // not two ISR reads in a row: that would be a poll loop (stalls)
    return rd(dma, kIsr);
  }
  uint32_t ispr0() { return rd(scs, 0x200); }
};
}  // namespace

TEST(Dma, Spi1FifteenBytesFlashToSramBackToBackWithTcAtTheLastByte) {
  Rig r;
  r.clock.cycles = 1000;
  const uint64_t t0 = r.start_spi1(15, kTcie);
  r.clock.cycles = t0 + 15 * kByteCycles - 1;
  EXPECT_EQ(r.isr() & tcif(1), 0u);
  EXPECT_EQ(rd(r.dma, cndtr(1)), 1u);
  r.clock.cycles = t0 + 15 * kByteCycles;
  const uint32_t isr = r.isr();
  EXPECT_EQ(isr & (gif(1) | tcif(1) | htif(1) | teif(1)), gif(1) | tcif(1) | htif(1));
  EXPECT_EQ(isr & (tcif(2) | teif(2)), tcif(2));
  ASSERT_EQ(r.slave1.times.size(), 15u);
  for (unsigned i = 0; i < 15; ++i) {
    EXPECT_EQ(r.slave1.times[i], t0 + (i + 1) * kByteCycles) << "byte " << i;  // back to back
    EXPECT_EQ(r.slave1.mosi_seen[i], 0x10 + i);
    EXPECT_EQ(r.sram[kRxInSram - kSramBase + i], 0xA1 + i);
  }
  EXPECT_EQ(r.sram[kRxInSram - kSramBase + 15], 0u);  // nothing beyond CNDTR items
  EXPECT_EQ(rd(r.dma, cndtr(1)), 0u);
  EXPECT_EQ(rd(r.dma, cndtr(2)), 0u);
  EXPECT_TRUE(rd(r.dma, ccr(1)) & kEn);  // enabled but idle after TC
  const uint32_t sr = rd(r.spi1, 0x08);
  EXPECT_EQ(sr & ((1u << 7) | (3u << 9) | (3u << 11) | 1u), 0u);  // not BSY, FIFOs empty
  EXPECT_EQ(r.log.count(), 0u);
  EXPECT_EQ(r.slave2.times.size(), 0u);
}

TEST(Dma, BothBusesAtOnceEachOnItsOwnChannels) {
  Rig r;
  wr(r.spi2, 0x00, 3u | (1u << 2) | (1u << 3) | (1u << 8) | (1u << 9) | (1u << 6));  // SPI2 /4: 32 cycles
  const uint64_t t0 = r.start_spi1(15, kTcie);
  wr(r.spi2, 0x04, kCr2Base | kRxdmaen);
  r.channel(3, kReqSpi2Rx, kSpi2Base + kSpiDr, kRxInSram + 0x100, 24, kTcie);
  r.channel(4, kReqSpi2Tx, kSpi2Base + kSpiDr, kTxInFlash, 24, kDir);
  wr(r.spi2, 0x04, kCr2Base | kRxdmaen | kTxdmaen);
  r.clock.cycles = t0 + 24 * 32 - 1;
  EXPECT_EQ(r.isr() & (tcif(1) | tcif(3)), 0u);
  r.clock.cycles = t0 + 24 * 32;
  EXPECT_EQ(r.isr() & (tcif(1) | tcif(3)), tcif(3));
  EXPECT_EQ(r.ispr0() & ((1u << 11) | (1u << 13)), 1u << 13);  // DMA1_Channel3
  r.clock.cycles = t0 + 15 * kByteCycles;
  EXPECT_EQ(r.isr() & (tcif(1) | tcif(3)), tcif(1) | tcif(3));
  EXPECT_EQ(r.slave2.times.back(), t0 + 24 * 32);
  EXPECT_EQ(r.sram[kRxInSram - kSramBase + 0x100 + 23], 0xA0 + 24);
  EXPECT_EQ(r.sram[kRxInSram - kSramBase + 14], 0xA0 + 15);
  EXPECT_EQ(r.log.count(), 0u);
}

TEST(Dma, TxFromSramAndHalfTransferAtHalf) {
  Rig r;
  for (int i = 0; i < 15; ++i) r.sram[0x40 + i] = static_cast<uint8_t>(0x80 + i);
  const uint64_t t0 = r.start_spi1(15, kHtie, kSramBase + 0x40);
  r.clock.cycles = t0 + 8 * kByteCycles - 1;  // HT when CNDTR reaches 15 / 2 = 7
  EXPECT_EQ(r.isr() & htif(1), 0u);
  EXPECT_EQ(r.ispr0() & (1u << 11), 0u);
  r.clock.cycles = t0 + 8 * kByteCycles;
  EXPECT_EQ(r.isr() & (htif(1) | tcif(1)), htif(1));
  EXPECT_EQ(rd(r.dma, cndtr(1)), 7u);
  EXPECT_NE(r.ispr0() & (1u << 11), 0u);  // HTIE: the half-transfer line pends IRQ 11
  r.clock.cycles = t0 + 15 * kByteCycles;
  EXPECT_NE(r.isr() & tcif(1), 0u);
  ASSERT_EQ(r.slave1.mosi_seen.size(), 15u);
  EXPECT_EQ(r.slave1.mosi_seen[14], 0x8E);
}

TEST(Dma, IfcrClearsFlagsAndTheNvicLineIsLevelSensitive) {
  Rig r;
  const uint64_t t0 = r.start_spi1(4, kTcie);
  EXPECT_EQ(r.ispr0() & (1u << 11), 0u);
  r.clock.cycles = t0 + 4 * kByteCycles;
  EXPECT_NE(r.ispr0() & (1u << 11), 0u);
  wr(r.scs, 0x280, 1u << 11);  // ICPR while TCIF & TCIE still assert the line: pends again
  EXPECT_NE(r.ispr0() & (1u << 11), 0u);
  wr(r.dma, kIfcr, tcif(1));  // clears TCIF1 only: GIF1 and HTIF1 stay
  EXPECT_EQ(r.isr() & 0xFu, gif(1) | htif(1));
  EXPECT_NE(r.ispr0() & (1u << 11), 0u);  // the NVIC latched it: pending until ICPR
  wr(r.scs, 0x280, 1u << 11);
  EXPECT_EQ(r.ispr0() & (1u << 11), 0u);
  wr(r.dma, kIfcr, gif(2));  // CGIF2 clears all of channel 2's flags
  EXPECT_EQ(r.isr() & 0xF0u, 0u);
  wr(r.dma, kIfcr, gif(1));
  EXPECT_EQ(r.isr(), 0u);
  // An interrupt enable set on a flag already set raises the line too.
  wr(r.dma, ccr(1), kMinc);
  wr(r.dma, cndtr(1), 1);
  wr(r.dma, ccr(1), kMinc | kEn);
  wr(r.dma, ccr(2), kMinc | kDir);
  wr(r.dma, cndtr(2), 1);
  wr(r.dma, ccr(2), kMinc | kDir | kEn);
  r.clock.cycles += kByteCycles;
  EXPECT_NE(r.isr() & tcif(1), 0u);
  EXPECT_EQ(r.ispr0() & (1u << 11), 0u);
  wr(r.dma, ccr(1), kMinc | kEn | kTcie);  // (CCR change while enabled: reported)
  EXPECT_NE(r.ispr0() & (1u << 11), 0u);
}

TEST(Dma, CountAndAddressesAreReadOnlyWhileEnabled) {
  Rig r;
  r.channel(3, kReqSpi2Rx, kSpi2Base + kSpiDr, kRxInSram, 5, 0);
  wr(r.dma, cndtr(3), 9);
  wr(r.dma, cmar(3), kSramBase);
  wr(r.dma, cpar(3), kSpi1Base + kSpiDr);
  EXPECT_EQ(rd(r.dma, cndtr(3)), 5u);
  EXPECT_EQ(rd(r.dma, cmar(3)), kRxInSram);
  EXPECT_EQ(rd(r.dma, cpar(3)), kSpi2Base + kSpiDr);
  ASSERT_EQ(r.log.distinct().size(), 3u);
  EXPECT_EQ(r.log.distinct()[0].address, kDma1Base + cndtr(3));
  EXPECT_TRUE(r.log.distinct()[0].write);
  wr(r.dma, ccr(3), rd(r.dma, ccr(3)) & ~kEn);
  wr(r.dma, cndtr(3), 9);
  EXPECT_EQ(rd(r.dma, cndtr(3)), 9u);
  EXPECT_EQ(r.log.count(), 3u);  // disabling and writing while disabled are fine
}

TEST(Dma, BadMemoryAddressIsATransferErrorThatDisablesTheChannel) {
  Rig r;
  const uint64_t t0 = r.start_spi1(4, kTeie, kTxInFlash);
  wr(r.dma, ccr(1), kMinc | kTeie);  // re-program the RX channel towards no memory
  wr(r.dma, cmar(1), 0x30000000u);
  wr(r.dma, ccr(1), kMinc | kTeie | kEn);
  EXPECT_EQ(r.isr() & teif(1), 0u);
  r.clock.cycles = t0 + kByteCycles;
  EXPECT_EQ(r.isr() & (gif(1) | teif(1) | tcif(1)), gif(1) | teif(1));
  EXPECT_EQ(rd(r.dma, ccr(1)) & kEn, 0u);
  EXPECT_EQ(rd(r.dma, cndtr(1)), 4u);
  EXPECT_NE(r.ispr0() & (1u << 11), 0u);  // TEIE
  r.clock.cycles = t0 + 4 * kByteCycles;
  EXPECT_EQ(rd(r.spi1, 0x08) & 1u, 1u);  // later bytes wait in the RX FIFO (no channel)

  Rig t;  // TX from an address outside flash and SRAM: the first request fails
  wr(t.spi1, 0x04, kCr2Base | kTxdmaen);
  t.channel(5, kReqSpi1Tx, kSpi1Base + kSpiDr, 0x08080000u, 3, kDir);
  EXPECT_EQ(t.isr() & (teif(5) | tcif(5)), teif(5));
  EXPECT_EQ(rd(t.dma, ccr(5)) & kEn, 0u);
  EXPECT_TRUE(t.slave1.times.empty());
  EXPECT_EQ(t.log.count(), 0u);  // a bus error is modelled, not an unmodelled access
}

TEST(Dma, PeripheralAddressOtherThanTheRequestingSpiDrIsReportedWithTeif) {
  Rig r;
  wr(r.spi1, 0x04, kCr2Base | kTxdmaen);
  r.channel(2, kReqSpi1Tx, kSpi2Base + kSpiDr, kTxInFlash, 3, kDir);  // SPI1 request, SPI2 DR
  EXPECT_NE(r.isr() & teif(2), 0u);
  EXPECT_EQ(rd(r.dma, ccr(2)) & kEn, 0u);
  ASSERT_EQ(r.log.distinct().size(), 1u);
  EXPECT_EQ(r.log.distinct()[0].address, kSpi2Base + kSpiDr);
  EXPECT_NE(std::string(r.log.distinct()[0].peripheral).find("CPAR"), std::string::npos);
  EXPECT_TRUE(r.slave1.times.empty());
  EXPECT_TRUE(r.slave2.times.empty());

  Rig h;  // 16-bit items on an 8-bit SPI: reported, TEIF
  wr(h.spi1, 0x04, kCr2Base | kTxdmaen);
  h.channel(2, kReqSpi1Tx, kSpi1Base + kSpiDr, kTxInFlash, 3, kDir | (1u << 8));
  EXPECT_NE(h.isr() & teif(2), 0u);
  ASSERT_EQ(h.log.distinct().size(), 1u);
  EXPECT_EQ(h.log.distinct()[0].address, kDma1Base + ccr(2));
}

TEST(Dma, DmamuxRoutesOnlyTheSelectedRequest) {
  Rig r;
  // Channels 1/2 serve SPI2's requests: SPI1's DMA requests find no channel.
  wr(r.spi1, 0x04, kCr2Base | kRxdmaen | kTxdmaen);
  r.channel(1, kReqSpi2Rx, kSpi2Base + kSpiDr, kRxInSram, 2, 0);
  r.channel(2, kReqSpi2Tx, kSpi2Base + kSpiDr, kTxInFlash, 2, kDir);
  r.clock.cycles += 10 * kByteCycles;
  EXPECT_TRUE(r.slave1.times.empty());
  EXPECT_EQ(rd(r.dma, cndtr(1)), 2u);
  EXPECT_TRUE(r.slave2.times.empty());         // SPI2 has no DMA requests enabled
  EXPECT_TRUE(r.spi1.write(kSpiDr, 1, 0x33));  // a polled byte on SPI1 stays in its FIFO
  r.clock.cycles += kByteCycles;
  EXPECT_EQ(rd(r.spi1, 0x08) & 1u, 1u);
  EXPECT_EQ(rd(r.dma, cndtr(1)), 2u);
  // SPI2 turns its requests on: now the channels move SPI2's bytes.
  wr(r.spi2, 0x04, kCr2Base | kRxdmaen | kTxdmaen);
  r.clock.cycles += 2 * kByteCycles;
  EXPECT_EQ(rd(r.dma, cndtr(1)), 0u);
  ASSERT_EQ(r.slave2.mosi_seen.size(), 2u);
  EXPECT_EQ(r.slave2.mosi_seen[1], 0x11);
  EXPECT_EQ(r.sram[kRxInSram - kSramBase + 1], 0xA2);
  EXPECT_EQ(r.log.count(), 0u);
  // Re-routing through DMAMUX while enabled: channel 1 now answers SPI1's RX request.
  wr(r.dma, ccr(1), 0);
  wr(r.dma, cndtr(1), 1);
  wr(r.dma, cpar(1), kSpi1Base + kSpiDr);
  wr(r.dma, ccr(1), kMinc | kEn);
  wr(r.mux, 0x00, kReqSpi1Rx);  // the byte waiting in SPI1's RX FIFO is taken at once
  EXPECT_EQ(rd(r.dma, cndtr(1)), 0u);
  EXPECT_EQ(rd(r.spi1, 0x08) & 1u, 0u);
}

TEST(Dma, CircularModeReloadsTheCount) {
  Rig r;
  const uint64_t t0 = r.start_spi1(3, kCirc);
  r.clock.cycles = t0 + 5 * kByteCycles;       // TX channel stops after 3, RX wraps after 3
  EXPECT_TRUE(r.spi1.write(kSpiDr, 1, 0x66));  // two more bytes, polled (the TX channel is done)
  EXPECT_TRUE(r.spi1.write(kSpiDr, 1, 0x77));
  r.clock.cycles += 2 * kByteCycles;
  EXPECT_NE(r.isr() & tcif(1), 0u);
  EXPECT_EQ(rd(r.dma, cndtr(1)), 1u);                  // 5 items: 3, wrap, 2 more
  EXPECT_EQ(r.sram[kRxInSram - kSramBase + 1], 0xA5);  // the 5th byte overwrote the 2nd
}

TEST(Dma, PollingAnUnchangedIsrStallsToTheNextByte) {
  Rig r;
  const uint64_t t0 = r.start_spi1(15, 0);
  rd(r.dma, kIsr);
  while (!(rd(r.dma, kIsr) & tcif(1))) {
  }
  EXPECT_EQ(r.clock.cycles, t0 + 15 * kByteCycles);
}

TEST(Dmamux, OnlyRequestRoutingIsModelled) {
  Rig r;
  wr(r.mux, 0x3C, kReqSpi2Tx);
  EXPECT_EQ(r.mux.request(15), kReqSpi2Tx);
  EXPECT_EQ(rd(r.mux, 0x80), 0u);  // CSR
  EXPECT_EQ(r.log.count(), 0u);
  wr(r.mux, 0x04, kReqSpi1Tx | (1u << 16));  // SE: synchronisation is not modelled
  wr(r.mux, 0x100, 1u << 16);                // request generator 0 enabled
  EXPECT_EQ(r.log.distinct().size(), 2u);
  uint32_t v = 0;
  EXPECT_FALSE(r.mux.read(0x200, 4, v));
}

// The board's wiring as FootMcu's sleep loop uses it: with a DMA channel IRQ enabled in the
// NVIC, next_event_cycle() stops at each SPI byte and wake_pending() turns true exactly at
// the transfer-complete cycle; nothing changes for a firmware without DMA.
TEST(BoardDma, SleepStopsAtEachByteAndWakesAtTransferComplete) {
  VirtualClock clock;
  std::vector<uint8_t> flash(kFlashSize, 0x5A), sram(kSramSize, 0);
  uint32_t pc = 0;
  Board board(
      clock, flash, 1, 0.0, false, pc, [](uint32_t, uint32_t) {}, [] {});
  board.dma.set_memory(&flash, &sram);
  wr(board.rcc, 0x60, 1u << 12);  // SPI1EN; DMA1EN/DMAMUX1EN still off
  wr(board.spi1, 0x04, kCr2Base | kRxdmaen | kTxdmaen);
  wr(board.spi1, 0x00, 3u | (1u << 2) | (3u << 3) | (1u << 8) | (1u << 9) | (1u << 6));
  wr(board.dmamux, 0x00, kReqSpi1Rx);
  wr(board.dmamux, 0x04, kReqSpi1Tx);
  wr(board.dma, cpar(1), kSpi1Base + kSpiDr);
  wr(board.dma, cmar(1), kRxInSram);
  wr(board.dma, cndtr(1), 15);
  wr(board.dma, cpar(2), kSpi1Base + kSpiDr);
  wr(board.dma, cmar(2), kTxInFlash);
  wr(board.dma, cndtr(2), 15);
  wr(board.dma, ccr(1), kMinc | kTcie | kEn);
  wr(board.dma, ccr(2), kMinc | kDir | kEn);
  EXPECT_EQ(board.spi1.bytes(), 0u);  // DMA clock off: no request is served
  EXPECT_EQ(rd(board.dma, cndtr(2)), 15u);
  EXPECT_EQ(board.next_event_cycle(), UINT64_MAX);
  wr(board.rcc, 0x48, 1u | 4u);        // DMA1EN | DMAMUX1EN
  wr(board.dmamux, 0x04, kReqSpi1Tx);  // (any DMA access re-raises the pending requests)
  const uint64_t t0 = clock.cycles;
  EXPECT_EQ(rd(board.dma, cndtr(2)), 11u);          // shift register + 3 bytes in the TX FIFO
  EXPECT_EQ(board.next_event_cycle(), UINT64_MAX);  // IRQ 11 not enabled: nothing can wake
  EXPECT_FALSE(board.wake_pending());
  wr(board.scs, 0x100, 1u << 11);  // NVIC ISER: DMA1_Channel1
  int events = 0;
  while (!board.wake_pending()) {
    const uint64_t next = board.next_event_cycle();
    ASSERT_NE(next, UINT64_MAX);
    ASSERT_GT(next, clock.cycles);
    clock.cycles = next;
    ++events;
  }
  EXPECT_EQ(clock.cycles, t0 + 15 * kByteCycles);
  EXPECT_EQ(events, 15);
  EXPECT_EQ(sram[kRxInSram - kSramBase + 14], 0xFFu);  // MISO idle high: nothing selected
  EXPECT_EQ(board.next_event_cycle(), UINT64_MAX);     // idle after the last byte
  EXPECT_EQ(board.next_wake_cycle(), UINT64_MAX);      // no SysTick, no FDCAN line
  wr(board.dma, kIfcr, gif(1));
  wr(board.scs, 0x280, 1u << 11);
  EXPECT_FALSE(board.wake_pending());
  EXPECT_EQ(board.log.count(), 0u);
}
