// The whole emulated MCU running the emulator's own test firmware (test_elf/probe.c),
// flashed with tools/flash: boot from the vector table, clocks, SPI sensors, CAN in and out,
// watchdog, software reset, flash programming persisted in the image, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "sf/emu/foot_mcu.hpp"

using namespace sf::emu;
namespace fs = std::filesystem;

namespace {
constexpr uint64_t kMs = 1'000'000;

std::string flash_probe(const std::string &name) {
  const fs::path dir = fs::temp_directory_path() / "sf_emu_tests";
  fs::create_directories(dir);
  const fs::path image = dir / (name + ".img");
  const std::string cmd = std::string(SF_PYTHON) + " " + SF_SOURCE_DIR + "/tools/flash " + SF_EMU_PROBE_ELF +
                          " --image " + image.string() + " --node LF > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return image.string();
}

std::vector<CanFdFrame> drain(FootMcu &mcu) {
  std::vector<CanFdFrame> out;
  CanFdFrame f;
  while (mcu.pop_tx(f)) out.push_back(f);
  return out;
}

std::vector<CanFdFrame> run(FootMcu &mcu, uint64_t until_ns, uint64_t step_ns = 100'000) {
  std::vector<CanFdFrame> out;
  for (uint64_t t = mcu.now_ns() + step_ns; t <= until_ns; t += step_ns) {
    mcu.run_until(t);
    for (const auto &f : drain(mcu)) out.push_back(f);
  }
  return out;
}

std::vector<CanFdFrame> with_id(const std::vector<CanFdFrame> &frames, uint32_t id) {
  std::vector<CanFdFrame> out;
  for (const auto &f : frames) {
    if (f.id == id) out.push_back(f);
  }
  return out;
}

CanFdFrame command(uint8_t code, uint64_t t_ns) {
  CanFdFrame f;
  f.id = 0x123;
  f.len = 12;
  f.flags = kCanFdFlagFdf | kCanFdFlagBrs;
  f.data[0] = code;
  for (int i = 1; i < 12; ++i) f.data[i] = static_cast<uint8_t>(0x10 + i);
  f.t_ns = t_ns;
  return f;
}

// Boots the probe for 20 ms, sends it one command and returns the frames with reply_id
// of the next 5 ms.
std::vector<CanFdFrame> command_reply(FootMcu &mcu, uint8_t code, uint32_t reply_id) {
  run(mcu, 20 * kMs);
  mcu.push_rx(command(code, 20 * kMs));
  return with_id(run(mcu, 25 * kMs), reply_id);
}

FootMcu::Options quiet() {
  FootMcu::Options o;
  o.report_unmodelled = true;
  return o;
}
}  // namespace

TEST(ProbeFirmware, BootsIdentifiesSensorsAndStreams) {
  FootMcu mcu(flash_probe("boot"), quiet());
  const auto frames = with_id(run(mcu, 205 * kMs), 0x7A0);
  ASSERT_GE(frames.size(), 19u);
  const CanFdFrame &f = frames.back();
  EXPECT_EQ(f.len, 32);
  EXPECT_EQ(f.flags, kCanFdFlagFdf | kCanFdFlagBrs);
  EXPECT_EQ(f.data[4], 0x71);                     // sole WHO_AM_I
  EXPECT_EQ(f.data[5], 0x71);                     // shank WHO_AM_I
  EXPECT_EQ(f.data[6] | f.data[7] << 8, 0xFF26);  // ADC reset acknowledge
  const int16_t accel_z = static_cast<int16_t>(f.data[12] | f.data[13] << 8);
  EXPECT_NEAR(accel_z, 16384, 400);    // 1 g at +-2 g full scale, plus bias and noise
  EXPECT_EQ(f.data[14] & 0x0C, 0x0C);  // RCC_CSR after power-on: PINRSTF | BORRSTF
  // One status frame per 10 ms of virtual time, and the ADC read at its 1 kHz DRDY.
  EXPECT_EQ((frames[10].t_ns - frames[0].t_ns), 100 * kMs);
  const uint32_t adc_frames = f.data[16] | f.data[17] << 8;
  EXPECT_NEAR(adc_frames, 200, 3);
  std::string why;
  EXPECT_TRUE(mcu.clock_tree_ok(&why)) << why;
  EXPECT_EQ(mcu.counters().unmodelled_accesses, 0u);
  EXPECT_FALSE(mcu.lockup().locked);
  EXPECT_NEAR(static_cast<double>(mcu.counters().wfi_sleeps), 205.0, 3.0);
}

TEST(ProbeFirmware, ReceivesThroughFiltersAndEchoes) {
  FootMcu mcu(flash_probe("echo"), quiet());
  run(mcu, 20 * kMs);
  mcu.push_rx(command(0x42, 20 * kMs));
  CanFdFrame other = command(0x42, 20 * kMs);
  other.id = 0x321;  // outside the probe's filter
  mcu.push_rx(other);
  const auto echo = with_id(run(mcu, 30 * kMs), 0x7A2);
  ASSERT_EQ(echo.size(), 1u);
  EXPECT_EQ(echo[0].len, 12);
  EXPECT_EQ(echo[0].data[0], 0x42);
  EXPECT_EQ(echo[0].data[11], 0x1B);
  EXPECT_EQ(mcu.counters().can_rx_frames, 1u);
  EXPECT_EQ(mcu.counters().can_rx_filtered, 1u);
}

TEST(ProbeFirmware, HungFirmwareIsResetByTheWatchdog) {
  FootMcu mcu(flash_probe("watchdog"), quiet());
  auto all = run(mcu, 50 * kMs);
  mcu.push_rx(command(0xDE, 50 * kMs));  // the probe stops kicking the IWDG
  for (const auto &f : run(mcu, 200 * kMs)) all.push_back(f);
  const auto frames = with_id(all, 0x7A0);
  EXPECT_EQ(mcu.counters().watchdog_resets, 1u);
  // Silence from the hang until the reset ~51 ms later (RLR 50 at 1 ms per count), then the
  // rebooted probe streams again and reports IWDGRSTF in RCC_CSR.
  uint64_t gap = 0;
  for (size_t i = 1; i < frames.size(); ++i) gap = std::max(gap, frames[i].t_ns - frames[i - 1].t_ns);
  EXPECT_GT(gap, 55 * kMs);
  EXPECT_LT(gap, 80 * kMs);
  ASSERT_FALSE(frames.empty());
  EXPECT_TRUE(frames.back().data[14] & 0x20);  // IWDGRSTF
}

TEST(ProbeFirmware, SoftwareResetRequest) {
  FootMcu mcu(flash_probe("reboot"), quiet());
  run(mcu, 30 * kMs);
  mcu.push_rx(command(0x5E, 30 * kMs));
  const auto frames = with_id(run(mcu, 100 * kMs), 0x7A0);
  EXPECT_EQ(mcu.counters().software_resets, 1u);
  ASSERT_FALSE(frames.empty());
  EXPECT_TRUE(frames.back().data[14] & 0x10);  // SFTRSTF
  const uint32_t ticks = frames.back().data[0] | frames.back().data[1] << 8;
  EXPECT_LT(ticks, 75u);  // counting again from boot
}

TEST(ProbeFirmware, FlashProgrammingIsPersistedInTheImage) {
  const std::string image = flash_probe("flash");
  {
    FootMcu mcu(image, quiet());
    run(mcu, 20 * kMs);
    mcu.push_rx(command(0xF1, 20 * kMs));
    const auto reply = with_id(run(mcu, 60 * kMs), 0x7A1);
    ASSERT_EQ(reply.size(), 1u);
    const uint32_t sr = reply[0].data[0] | reply[0].data[1] << 8;
    EXPECT_EQ(sr & 0xC3FAu, 0u);  // no error flag
    EXPECT_EQ(mcu.counters().flash_erases, 1u);
    EXPECT_EQ(mcu.counters().flash_programs, 1u);
    EXPECT_EQ(mcu.flash()[0x40000], 0x11);
    EXPECT_EQ(mcu.flash()[0x40007], 0x18);
  }
  std::ifstream in(image, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 512u * 1024u);
  EXPECT_EQ(static_cast<uint8_t>(bytes[0x40000]), 0x11);
  EXPECT_EQ(static_cast<uint8_t>(bytes[0x40008]), 0xFF);
}

TEST(ProbeFirmware, SpiDmaTransferWakesWfiAtTransferComplete) {
  FootMcu mcu(flash_probe("dma"), quiet());
  const auto reply = command_reply(mcu, 0xD3, 0x7A3);
  ASSERT_EQ(reply.size(), 1u);
  const uint8_t *d = reply[0].data.data();
  auto u32 = [d](int at) { return static_cast<uint32_t>(d[at] | d[at + 1] << 8 | d[at + 2] << 16 | d[at + 3] << 24); };
  EXPECT_EQ(d[1], 0x71);  // WHO_AM_I, moved into SRAM by DMA1 channel 1
  // Woken at the last byte's completion: 15 bytes of 8 x 256 cycles, plus the few cycles
  // between the wake and the firmware's CYCCNT read (a byte late would be 2048 more).
  const uint32_t elapsed = u32(16);
  EXPECT_GE(elapsed, 15u * 2048u);
  EXPECT_LT(elapsed, 15u * 2048u + 64u);
  EXPECT_EQ(u32(20) & 0xFFu, 0x77u);  // GIF, TCIF, HTIF of channels 1 and 2, no TEIF
  EXPECT_EQ(u32(24), 1u);             // one wfi: nothing woke it before the transfer completed
  EXPECT_EQ(d[28], 1);                // ICPR with the line still asserted: pending again
  EXPECT_EQ(d[29], 0);                // after IFCR and ICPR: not pending
  EXPECT_EQ(d[30], 0);                // CNDTR1
  EXPECT_EQ(mcu.counters().unmodelled_accesses, 0u);
  EXPECT_EQ(mcu.counters().spi_protocol_errors, 0u);
  EXPECT_FALSE(mcu.lockup().locked);
  // The probe's own polled SPI traffic goes on as before.
  const auto status = with_id(run(mcu, 60 * kMs), 0x7A0);
  ASSERT_FALSE(status.empty());
  EXPECT_EQ(status.back().data[4], 0x71);
}

// The TLB is filled by the emulator (core.cpp): data pages without execute permission so
// stores stay on Unicorn's fast path; code run from SRAM must still see its own rewrite.
TEST(ProbeFirmware, CodeRunFromSramSeesItsRewrite) {
  FootMcu mcu(flash_probe("sram_code"), quiet());
  const auto reply = command_reply(mcu, 0x5C, 0x7A4);
  ASSERT_EQ(reply.size(), 1u);
  EXPECT_EQ(reply[0].data[0], 0x11);
  EXPECT_EQ(reply[0].data[1], 0x22);
  EXPECT_FALSE(mcu.lockup().locked) << mcu.lockup().reason;
}

TEST(ProbeFirmware, FetchFromThePeripheralRegionIsAFault) {
  FootMcu mcu(flash_probe("xn_fetch"), quiet());
  EXPECT_TRUE(command_reply(mcu, 0x58, 0x7A2).empty());
  ASSERT_TRUE(mcu.lockup().locked);
  EXPECT_NE(mcu.lockup().reason.find("execute-never"), std::string::npos) << mcu.lockup().reason;
  EXPECT_NE(mcu.lockup().reason.find("0x40013000"), std::string::npos) << mcu.lockup().reason;
}

TEST(ProbeFirmware, DmaTransfersAreTheSameWhateverTheQuantum) {
  const std::string image = flash_probe("dma_determinism");
  FootMcu a(image, quiet()), b(image, quiet());
  for (FootMcu *m : {&a, &b}) {  // bit errors on both buses: their shared generator's order shows
    m->inject_spi_bit_errors(SpiBus::spi1_imus, 0.01);
    m->inject_spi_bit_errors(SpiBus::spi2_adc, 0.01);
  }
  std::vector<CanFdFrame> fa = run(a, 20 * kMs, 100'000), fb = run(b, 20 * kMs, 7'000);
  for (int i = 0; i < 3; ++i) {
    a.push_rx(command(0xD3, a.now_ns()));
    b.push_rx(command(0xD3, b.now_ns()));
    for (const auto &f : run(a, a.now_ns() + 3 * kMs, 100'000)) fa.push_back(f);
    for (const auto &f : run(b, b.now_ns() + 3 * kMs, 7'000)) fb.push_back(f);
  }
  EXPECT_EQ(with_id(fa, 0x7A3).size(), 3u);
  ASSERT_EQ(fa.size(), fb.size());
  for (size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(fa[i].t_ns, fb[i].t_ns) << "frame " << i;
    EXPECT_EQ(0, std::memcmp(fa[i].data.data(), fb[i].data.data(), fa[i].len)) << "frame " << i;
  }
  EXPECT_GT(a.counters().spi_bit_errors, 0u);
  EXPECT_EQ(a.counters().spi_bit_errors, b.counters().spi_bit_errors);
}

TEST(ProbeFirmware, SameSeedSameFramesWhateverTheQuantum) {
  const std::string image = flash_probe("determinism");
  FootMcu a(image, quiet()), b(image, quiet());
  FootMcu::Options other = quiet();
  other.seed = 99;
  FootMcu c(image, other);
  const auto fa = run(a, 100 * kMs, 100'000);
  const auto fb = run(b, 100 * kMs, 7'000);  // a different lockstep quantum
  const auto fc = run(c, 100 * kMs, 100'000);
  ASSERT_EQ(fa.size(), fb.size());
  bool noise_differs = false;
  for (size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(fa[i].t_ns, fb[i].t_ns);
    EXPECT_EQ(0, std::memcmp(fa[i].data.data(), fb[i].data.data(), fa[i].len)) << "frame " << i;
    noise_differs = noise_differs || std::memcmp(fa[i].data.data() + 8, fc[i].data.data() + 8, 6) != 0;
  }
  EXPECT_TRUE(noise_differs);  // another seed gives other sensor noise
}

TEST(ProbeFirmware, ImageErrorsAreReported) {
  EXPECT_THROW(FootMcu("/nonexistent/foot.img"), EmuError);
  const fs::path small = fs::temp_directory_path() / "sf_emu_tests" / "small.img";
  fs::create_directories(small.parent_path());
  std::ofstream(small) << "short";
  EXPECT_THROW(FootMcu(small.string()), EmuError);
}

TEST(ProbeFirmware, ErasedFlashLocksUpAndNeverSends) {
  const fs::path erased = fs::temp_directory_path() / "sf_emu_tests" / "erased.img";
  fs::create_directories(erased.parent_path());
  {
    std::ofstream out(erased, std::ios::binary);
    const std::vector<char> ff(512 * 1024, static_cast<char>(0xFF));
    out.write(ff.data(), static_cast<std::streamsize>(ff.size()));
  }
  FootMcu mcu(erased.string(), quiet());
  EXPECT_TRUE(run(mcu, 10 * kMs).empty());
  EXPECT_TRUE(mcu.lockup().locked);
  EXPECT_NE(mcu.lockup().reason.find("erased"), std::string::npos);
}

// Cycle micro-benchmarks (test_elf/cycle_bench.S, command 0xC7) against the Cortex-M4 TRM's
// instruction timings (DDI 0439 table 3-1: NOP 1, LDR 2, SUBS 1, BX 1 + P, B<cond> 1 not
// taken / 1 + P taken, P = 2 as the model assumes) and RM0440's flash read path as the probe
// configures it (FLASH_ACR: LATENCY 4, PRFTEN, ICEN, DCEN): one 64-bit flash word per read in
// LATENCY + 1 = 5 cycles; a branch to a missed line waits LATENCY = 4; with the prefetch a
// sequential word waits 5 less the cycles spent on the word before (4 NOPs: 1); a line in the
// 1 KiB instruction cache waits nothing; 2 KiB of straight code misses on every pass.
namespace {
struct CycleBench {
  uint32_t nops256_cold, nops256_warm, nops1024_cold, nops1024_again, loop_cold, loop_warm, apb, ahb, acr;
};

CycleBench cycle_bench(bool silicon) {
  FootMcu::Options o = quiet();
  o.silicon_timing = silicon;
  FootMcu mcu(flash_probe(silicon ? "cycles_silicon" : "cycles_m4"), o);
  const auto reply = command_reply(mcu, 0xC7, 0x7A5);
  EXPECT_EQ(reply.size(), 1u);
  CycleBench b{};
  if (reply.empty()) return b;
  uint32_t v[9];
  for (int i = 0; i < 9; ++i) std::memcpy(&v[i], reply[0].data.data() + 4 * i, 4);
  b = {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]};
  return b;
}
constexpr uint32_t kTail = 2 + 1 + 3;  // ldr (second CYCCNT read) + subs + bx lr
}  // namespace

TEST(ProbeFirmware, CycleMicroBenchmarksZeroWaitModel) {
  const CycleBench b = cycle_bench(false);
  EXPECT_EQ(b.nops256_cold, 256 + kTail);
  EXPECT_EQ(b.nops256_warm, 256 + kTail);
  EXPECT_EQ(b.nops1024_cold, 1024 + kTail);
  EXPECT_EQ(b.loop_warm, 100 * (1 + 2) + kTail);  // the table's branch: 2, taken or not
  EXPECT_EQ(b.apb, 8 * 2 + 3 + kTail);            // 8 loads, b
  EXPECT_EQ(b.ahb, b.apb);
}

TEST(ProbeFirmware, CycleMicroBenchmarksSiliconModel) {
  const CycleBench b = cycle_bench(true);
  EXPECT_EQ(b.acr & 0x70Fu, 0x704u);
  constexpr uint32_t kLatency = 4;
  // Sequential code: 64 words of 4 NOPs and the tail's word; cold: LATENCY for the branch
  // target, 1 for each of the 64 words after it; warm: all hits.
  EXPECT_EQ(b.nops256_cold, 256 + kTail + kLatency + 64 * 1);
  EXPECT_EQ(b.nops256_warm, 256 + kTail);
  // Cache-miss loop: 2 KiB, twice the cache: the second pass misses like the first.
  EXPECT_EQ(b.nops1024_cold, 1024 + kTail + kLatency + 256 * 1);
  EXPECT_EQ(b.nops1024_again, b.nops1024_cold);
  // Taken branches: 99 passes of subs (1) + bne taken (1 + P = 3), the last bne falls through
  // (1); cold: the loop's line misses once (LATENCY), the tail shares the loop's flash word.
  EXPECT_EQ(b.loop_warm, 99 * 4 + 2 + kTail);
  EXPECT_EQ(b.loop_cold, b.loop_warm + kLatency);
  // Peripheral bus: an APB2 register costs one wait state per access, an AHB2 one none.
  EXPECT_EQ(b.ahb, 8 * 2 + 3 + kTail);
  EXPECT_EQ(b.apb, b.ahb + 8);
}
