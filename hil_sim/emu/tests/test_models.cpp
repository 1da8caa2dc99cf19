// Sensor models at register level: MPU-9250 and ADS131M06, driven through their SPI slave
// interface as the MCU's SPI master would.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ads131m06.hpp"
#include "crc.hpp"
#include "mpu9250.hpp"
#include "virtual_clock.hpp"

using namespace sf::emu;

namespace {
const SpiLine kMode3{3, 1.0e6};
const SpiLine kMode1{1, 10.0e6};

std::vector<uint8_t> transfer(SpiSlave &s, VirtualClock &clock, const std::vector<uint8_t> &tx, const SpiLine &line) {
  std::vector<uint8_t> rx;
  s.select(clock.cycles);
  for (uint8_t b : tx) rx.push_back(s.exchange(b, line, clock.cycles));
  s.deselect(clock.cycles);
  return rx;
}

uint8_t mpu_read(Mpu9250 &m, VirtualClock &c, uint8_t reg) {
  return transfer(m, c, {uint8_t(reg | 0x80), 0}, kMode3)[1];
}
void mpu_write(Mpu9250 &m, VirtualClock &c, uint8_t reg, uint8_t v) { transfer(m, c, {reg, v}, kMode3); }

Mpu9250Params exact_mpu() {
  Mpu9250Params p;
  p.noise_scale = 0.0;
  p.accel_bias_g = p.gyro_bias_dps = 0.0;
  p.accel_bias_tempco_g_per_c = p.gyro_bias_tempco_dps_per_c = 0.0;
  p.sample_clock_error = 0.0;
  return p;
}

std::array<int16_t, 7> burst(Mpu9250 &m, VirtualClock &c) {
  std::vector<uint8_t> tx(15, 0);
  tx[0] = 0x3B | 0x80;
  const auto rx = transfer(m, c, tx, kMode3);
  std::array<int16_t, 7> w{};
  for (int i = 0; i < 7; ++i) w[i] = static_cast<int16_t>(rx[1 + 2 * i] << 8 | rx[2 + 2 * i]);
  return w;
}

void configure_fast(Mpu9250 &m, VirtualClock &c) {
  mpu_write(m, c, 0x1A, 0x01);  // DLPF 184 Hz, 1 kHz
  mpu_write(m, c, 0x1B, 0x18);  // +-2000 dps
  mpu_write(m, c, 0x1C, 0x18);  // +-16 g
  mpu_write(m, c, 0x1D, 0x01);
}
}  // namespace

TEST(Crc, KnownCheckValues) {
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16_ccitt(text, 9), 0x29B1);  // CRC-16/CCITT-FALSE check value
  EXPECT_EQ(crc32_ieee(text, 9), 0xCBF43926u);
}

TEST(VirtualClock, CyclesAndNanosecondsAt170MHz) {
  EXPECT_EQ(cycles_to_ns(170), 1000u);
  EXPECT_EQ(ns_to_cycles(1000), 170u);
  EXPECT_EQ(cycles_to_ns(170'000'000), 1'000'000'000u);
  EXPECT_EQ(ns_to_cycles(1), 1u);  // rounds up: the first cycle at or after t
  for (uint64_t ns : {0ull, 7ull, 99ull, 100ull, 123456789ull}) EXPECT_GE(cycles_to_ns(ns_to_cycles(ns)), ns);
}

TEST(Mpu9250, WhoAmIAndWrongIdInjection) {
  VirtualClock c;
  Mpu9250 m(c, 1);
  EXPECT_EQ(mpu_read(m, c, 0x75), 0x71);
  m.set_wrong_id(0x70);
  EXPECT_EQ(mpu_read(m, c, 0x75), 0x70);
  m.set_wrong_id(-1);
  EXPECT_EQ(mpu_read(m, c, 0x75), 0x71);
}

TEST(Mpu9250, HardResetRestoresDefaults) {
  VirtualClock c;
  Mpu9250 m(c, 1);
  EXPECT_EQ(mpu_read(m, c, 0x6B), 0x01);  // PWR_MGMT_1 reset value
  mpu_write(m, c, 0x1B, 0x18);
  mpu_write(m, c, 0x6A, 0x10);
  EXPECT_EQ(mpu_read(m, c, 0x1B), 0x18);
  EXPECT_EQ(mpu_read(m, c, 0x6A), 0x10);
  mpu_write(m, c, 0x6B, 0x80);  // H_RESET
  EXPECT_EQ(mpu_read(m, c, 0x1B), 0x00);
  EXPECT_EQ(mpu_read(m, c, 0x6A), 0x00);
  EXPECT_EQ(mpu_read(m, c, 0x6B), 0x01);
}

TEST(Mpu9250, ScaleFollowsFullScaleSetting) {
  VirtualClock c;
  Mpu9250 m(c, 1, exact_mpu());
  ImuTruth t;
  t.specific_force_mps2 = {0.0, 0.0, 9.80665};
  t.angular_rate_radps = {100.0 * M_PI / 180.0, 0.0, -200.0 * M_PI / 180.0};
  t.temperature_c = 31.0;
  m.set_truth(t);
  c.cycles += 170'000 * 5;
  auto w = burst(m, c);  // defaults: +-2 g (16384 LSB/g), +-250 dps (131 LSB/dps)
  EXPECT_EQ(w[2], 16384);
  EXPECT_EQ(w[4], 13100);
  EXPECT_EQ(w[6], -26200);
  EXPECT_EQ(w[3], static_cast<int16_t>(std::lround(10.0 * 333.87)));  // (31 - 21) * 333.87
  configure_fast(m, c);
  c.cycles += 170'000 * 5;
  w = burst(m, c);
  EXPECT_EQ(w[2], 2048);  // +-16 g
  EXPECT_EQ(w[4], 1640);  // +-2000 dps: 16.4 LSB/dps
  EXPECT_EQ(w[6], -3280);
}

TEST(Mpu9250, SaturatesAtFullScale) {
  VirtualClock c;
  Mpu9250 m(c, 1, exact_mpu());
  configure_fast(m, c);
  ImuTruth t;
  t.specific_force_mps2 = {20.0 * 9.80665, -20.0 * 9.80665, 0.0};
  m.set_truth(t);
  c.cycles += 170'000 * 5;
  auto w = burst(m, c);
  EXPECT_EQ(w[0], 32767);
  EXPECT_EQ(w[1], -32768);
  m.set_truth(ImuTruth{});
  m.set_saturated(true);
  c.cycles += 170'000;
  w = burst(m, c);
  EXPECT_EQ(w[0], 32767);
  EXPECT_EQ(w[4], 32767);
}

TEST(Mpu9250, NoiseMatchesDatasheetDensityOverBandwidth) {
  VirtualClock c;
  Mpu9250Params p = exact_mpu();
  p.noise_scale = 1.0;
  p.accel_bias_walk_g_per_rts = p.gyro_bias_walk_dps_per_rts = 0.0;
  Mpu9250 m(c, 7, p);
  configure_fast(m, c);
  m.set_truth(ImuTruth{});
  double sum = 0, sum2 = 0, gsum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    c.cycles += 170'000;
    const auto w = burst(m, c);
    sum += w[0];
    sum2 += static_cast<double>(w[0]) * w[0];
    gsum2 += static_cast<double>(w[4]) * w[4];
  }
  const double sd_lsb = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  const double expect_lsb = 300e-6 * std::sqrt(M_PI / 2 * 218.1) * 2048.0;  // A_DLPF_CFG 1: 218.1 Hz
  EXPECT_NEAR(sd_lsb, expect_lsb, 0.15 * expect_lsb);
  const double gyro_expect = 0.01 * std::sqrt(M_PI / 2 * 184.0) * 16.4;
  EXPECT_NEAR(std::sqrt(gsum2 / n), gyro_expect, 0.15 * gyro_expect);
}

TEST(Mpu9250, DataUpdateAtOutputRateAndStuckInjection) {
  VirtualClock c;
  Mpu9250 m(c, 3);
  configure_fast(m, c);
  c.cycles += 170'000 * 3 + 1000;
  const auto a = burst(m, c);
  c.cycles += 10'000;  // same 1 ms sample period
  EXPECT_EQ(burst(m, c), a);
  c.cycles += 170'000;
  const auto b = burst(m, c);
  EXPECT_NE(b, a);  // a new sample, with new noise
  m.set_stuck(true);
  c.cycles += 170'000;
  const auto s1 = burst(m, c);
  c.cycles += 170'000 * 3;
  EXPECT_EQ(burst(m, c), s1);
}

namespace {
std::vector<uint8_t> adc_frame(uint16_t cmd, std::vector<uint16_t> data, bool with_crc) {
  std::vector<uint8_t> f;
  auto put = [&f](uint16_t v) {
    f.push_back(uint8_t(v >> 8));
    f.push_back(uint8_t(v));
    f.push_back(0);
  };
  put(cmd);
  for (uint16_t d : data) put(d);
  if (with_crc) put(crc16_ccitt(f.data(), f.size()));
  f.resize(24, 0);
  return f;
}
uint16_t word16(const std::vector<uint8_t> &rx, size_t word) { return uint16_t(rx[3 * word] << 8 | rx[3 * word + 1]); }
int32_t code24(const std::vector<uint8_t> &rx, size_t word) {
  const uint32_t u = uint32_t(rx[3 * word]) << 16 | uint32_t(rx[3 * word + 1]) << 8 | rx[3 * word + 2];
  return int32_t(u ^ 0x800000u) - 0x800000;
}
Ads131m06Params exact_adc() {
  Ads131m06Params p;
  p.noise_scale = 0.0;
  p.offset_error = 0.0;
  p.clkin_error = 0.0;
  return p;
}
}  // namespace

TEST(Ads131m06, ResetAcknowledgeAndOutputCrc) {
  VirtualClock c;
  Ads131m06 a(c, 1);
  const auto rx = transfer(a, c, adc_frame(0, {}, false), kMode1);
  EXPECT_EQ(word16(rx, 0), 0xFF26);
  EXPECT_EQ(word16(rx, 7), crc16_ccitt(rx.data(), 21));
  const auto rx2 = transfer(a, c, adc_frame(0, {}, false), kMode1);
  EXPECT_EQ(word16(rx2, 0) & 0xFF00, 0x0500);  // STATUS: RESET flag, 24-bit words
}

TEST(Ads131m06, RegisterWriteReadAndInputCrc) {
  VirtualClock c;
  Ads131m06 a(c, 1);
  transfer(a, c, adc_frame(0x6000 | (2 << 7), {0x1110}, true), kMode1);      // WREG MODE
  auto rx = transfer(a, c, adc_frame(0xA000 | (2 << 7), {}, true), kMode1);  // RREG MODE
  EXPECT_EQ(word16(rx, 0), 0x4000 | (2 << 7));                               // WREG ack
  rx = transfer(a, c, adc_frame(0, {}, true), kMode1);
  EXPECT_EQ(word16(rx, 0), 0x1110);  // RESET flag cleared by the write
  // Input CRC is now enabled: a command with a bad CRC is not executed and STATUS says so.
  auto bad = adc_frame(0x6000 | (3 << 7), {0x3F02}, true);
  bad[7] ^= 0x01;
  transfer(a, c, bad, kMode1);
  rx = transfer(a, c, adc_frame(0, {}, true), kMode1);
  EXPECT_TRUE(word16(rx, 0) & (1u << 12));  // CRC_ERR
  EXPECT_EQ(a.reg(3), 0x3F0E);              // CLOCK unchanged
  rx = transfer(a, c, adc_frame(0, {}, true), kMode1);
  EXPECT_FALSE(word16(rx, 0) & (1u << 12));  // cleared by the good NULL frame
}

TEST(Ads131m06, DataReadyAtConfiguredOsr) {
  VirtualClock c;
  Ads131m06 a(c, 1, exact_adc());
  transfer(a, c, adc_frame(0x6000 | (3 << 7), {0x3F16}, false), kMode1);  // OSR 4096: 1 kHz
  const uint64_t start = c.cycles;
  int ready = 0;
  bool was_low = false;
  for (uint64_t t = start; t <= start + 170'000'000 / 10 + 850; t += 1700) {  // 100 ms in 10 us steps
    c.cycles = t;
    const bool low = a.drdy_low(t);
    if (low && !was_low) {
      ++ready;
      transfer(a, c, adc_frame(0, {}, false), kMode1);  // reading the data releases DRDY
      EXPECT_FALSE(a.drdy_low(t));
    }
    was_low = low && a.drdy_low(t);
  }
  EXPECT_EQ(ready, 100);
}

TEST(Ads131m06, BridgeCodesAreInverseCalibrationOfTheWrench) {
  VirtualClock c;
  Ads131m06 a(c, 1, exact_adc());
  std::array<double, 36> cal{};
  const double diag[6] = {800, 820, 2000, 20, 21, 19};
  for (int i = 0; i < 6; ++i) cal[i * 6 + i] = diag[i];
  cal[0 * 6 + 1] = 15.0;   // cross-talk Fx <- bridge 1
  cal[2 * 6 + 0] = -40.0;  // Fz <- bridge 0
  cal[3 * 6 + 4] = 0.5;
  const std::array<double, 6> x0{0.01, -0.02, 0.005, 0.0, 0.001, -0.003};
  a.set_calibration(cal, x0);
  const std::array<double, 6> w{50.0, -30.0, 400.0, 2.0, -1.5, 0.7};
  a.set_wrench(w);
  transfer(a, c, adc_frame(0x6000 | (3 << 7), {0x3F16}, false), kMode1);
  transfer(a, c, adc_frame(0, {}, false), kMode1);  // collects the WREG acknowledge
  c.cycles += 170'000 * 2;
  const auto rx = transfer(a, c, adc_frame(0, {}, false), kMode1);
  EXPECT_EQ(word16(rx, 0) & 0x3F, 0x3F);  // STATUS: all six DRDY bits
  // Reconstruct w = C (x - x0) from the codes, as the firmware does.
  double x[6];
  for (int ch = 0; ch < 6; ++ch) x[ch] = code24(rx, 1 + ch) / 8388608.0 - x0[ch];
  for (int r = 0; r < 6; ++r) {
    double wr = 0;
    for (int k = 0; k < 6; ++k) wr += cal[r * 6 + k] * x[k];
    EXPECT_NEAR(wr, w[r], 2000.0 * 2.0 / 8388608.0 + 1e-9) << "row " << r;
  }
}

TEST(Ads131m06, ResetPinPulseLengthSelectsResetOrSync) {
  VirtualClock c;
  Ads131m06 a(c, 1);
  transfer(a, c, adc_frame(0, {}, false), kMode1);  // consume the power-on acknowledge
  a.sync_reset_pin(false, c.cycles);
  c.cycles += 170 * 100;  // 100 us < 2048 CLKIN periods (250 us): SYNC only
  a.sync_reset_pin(true, c.cycles);
  EXPECT_NE(word16(transfer(a, c, adc_frame(0, {}, false), kMode1), 0), 0xFF26);
  a.sync_reset_pin(false, c.cycles);
  c.cycles += 170 * 300;
  a.sync_reset_pin(true, c.cycles);
  EXPECT_EQ(word16(transfer(a, c, adc_frame(0, {}, false), kMode1), 0), 0xFF26);
}

TEST(Ads131m06, CrcErrorInjectionCorruptsOutputCrc) {
  VirtualClock c;
  Ads131m06 a(c, 1);
  a.set_crc_error_rate(1.0);
  const auto rx = transfer(a, c, adc_frame(0, {}, false), kMode1);
  EXPECT_NE(word16(rx, 7), crc16_ccitt(rx.data(), 21));
  EXPECT_EQ(a.crc_errors_injected(), 1u);
}
