// ADS131M06 6-channel 24-bit delta-sigma ADC (TI SBAS963) on SPI mode 1: frames of 16/24/32
// bit words (WLENGTH), commands NULL, RESET, STANDBY, WAKEUP, LOCK, UNLOCK, RREG (single and
// multiple), WREG; the answer to a frame's command comes in the next frame (reset
// acknowledge 0xFF26, WREG acknowledge, STATUS for NULL); output CRC-16 always, input CRC
// checked when MODE.RX_CRC_EN is set (CCITT or ANSI per CRC_TYPE, STATUS.CRC_ERR on a bad
// command); conversions at fMOD / OSR with DRDY low until the data are read; SYNC/RESET pin
// (a low pulse longer than 2048 CLKIN periods resets, a shorter one resynchronises);
// per-channel PGA gain, offset and gain calibration registers.
//
// The six bridge signals come from the true ankle wrench through the inverse of the
// calibration: x = C^-1 w + x0 (normalised units, code = x * gain * 2^23), plus a small
// per-channel offset error and white noise.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "prng.hpp"
#include "spi_slave.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

struct Ads131m06Params {
  double noise_code_rms = 12.0;  // OSR 4096, gain 1: ~1.5 uV rms on 1.2 V full scale
  double offset_error = 2e-5;    // +-, normalised units (ADC offset, after the bridge x0)
  double clkin_error = 50e-6;    // CLKIN oscillator tolerance, +-50 ppm
  double clkin_hz = 8.192e6;     // fMOD = CLKIN / 2
  double noise_scale = 1.0;
};

class Ads131m06 : public SpiSlave {
 public:
  Ads131m06(const VirtualClock &clock, uint64_t seed, const Ads131m06Params &params = {});
  // Physical calibration of the bridges: w = C (x - x0) (row-major 6x6, from the config page).
  void set_calibration(const std::array<double, 36> &c, const std::array<double, 6> &x0);
  void set_wrench(const std::array<double, 6> &wrench) { wrench_ = wrench; }
  void power_on();

  void set_stuck(bool stuck) { stuck_ = stuck; }
  void set_saturated(bool saturated) { saturated_ = saturated; }
  void set_crc_error_rate(double per_frame) { crc_error_rate_ = per_frame; }
  uint64_t crc_errors_injected() const { return crc_errors_; }
  uint64_t mode_errors() const { return mode_errors_; }

  bool drdy_low(uint64_t now) const;              // DRDY pin (active low)
  void sync_reset_pin(bool level, uint64_t now);  // SYNC/RESET pin level changed

  void select(uint64_t now) override;
  void deselect(uint64_t now) override;
  uint8_t exchange(uint8_t mosi, const SpiLine &line, uint64_t now) override;

  uint16_t reg(unsigned address) const { return regs_[address & 0x3F]; }

 private:
  unsigned word_bytes() const;
  uint64_t conversion_cycles() const;
  uint64_t latest_conversion(uint64_t now) const;  // index of the newest finished conversion
  void reset_device(uint64_t now);
  void restart_conversions(uint64_t now);
  void compute_codes();
  void put_word16(uint16_t value);
  void put_word24(int32_t code);
  void execute(uint64_t now);
  uint16_t status() const;
  uint16_t frame_crc(const uint8_t *data, size_t len) const;

  const VirtualClock &clock_;
  Prng prng_;
  Ads131m06Params params_;
  std::array<double, 36> c_inv_{};
  std::array<double, 6> x0_{}, offset_err_{}, wrench_{};
  std::array<uint16_t, 64> regs_{};
  std::array<int32_t, 6> codes_{};
  double clkin_factor_ = 1.0;
  uint64_t grid_anchor_ = 0;  // conversions finish at anchor + (k + 1) * period
  uint64_t read_index_ = 0;   // conversions [1 .. read_index_] have been read
  uint64_t computed_index_ = 0;
  bool crc_err_ = false;
  bool in_reset_ = false;
  uint64_t reset_pin_low_at_ = 0;
  uint16_t response_ = 0;  // answer to the previous frame's command
  bool response_is_status_ = true;
  int multi_read_count_ = 0;  // RREG of several registers: they follow the answer
  unsigned multi_read_address_ = 0;
  bool locked_ = false, standby_ = false, stuck_ = false, saturated_ = false;
  double crc_error_rate_ = 0.0;
  uint64_t crc_errors_ = 0, mode_errors_ = 0;
  // current frame
  bool selected_ = false;
  std::vector<uint8_t> out_, in_;
  size_t out_pos_ = 0;
  unsigned frame_word_bytes_ = 3;
};

}  // namespace sf::emu
