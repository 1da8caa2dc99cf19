// MPU-9250 6-axis IMU on SPI (InvenSense PS-MPU-9250A-01 / RM-MPU-9250A-00): register file
// with reset values, H_RESET, WHO_AM_I 0x71, auto-increment burst access (address byte with
// bit 7 = read), and the accel/temperature/gyro data registers produced from the true
// specific force, angular rate and temperature at the output data rate set by CONFIG,
// SMPLRT_DIV and GYRO_CONFIG.FCHOICE_B: DLPF (first order at the configured bandwidth),
// per-device bias (uniform within the trimmed range) with temperature coefficient and a
// random walk (bias instability), white noise at the datasheet noise density over the
// filter bandwidth, scale per FS_SEL, rounding to int16 LSBs and saturation at full scale.
// The sensor's own sample clock deviates slightly from nominal, as a real part's does.
#pragma once

#include <array>
#include <cstdint>

#include "prng.hpp"
#include "sf/emu/foot_mcu.hpp"
#include "spi_slave.hpp"
#include "virtual_clock.hpp"

namespace sf::emu {

struct Mpu9250Params {
  double accel_noise_g_per_rthz = 300e-6;     // datasheet: 300 ug/sqrt(Hz)
  double gyro_noise_dps_per_rthz = 0.01;      // datasheet: 0.01 dps/sqrt(Hz)
  double accel_bias_g = 0.004;                // +-4 mg after factory trim and board offset cal
  double gyro_bias_dps = 0.5;                 // +-0.5 dps (datasheet ZRO +-5 dps untrimmed)
  double accel_bias_tempco_g_per_c = 0.0005;  // +-0.5 mg/degC
  double gyro_bias_tempco_dps_per_c = 0.03;   // +-0.03 dps/degC
  double accel_bias_walk_g_per_rts = 2e-5;    // bias instability as a random walk
  double gyro_bias_walk_dps_per_rts = 0.002;
  double sample_clock_error = 0.002;  // +-0.2 % internal oscillator deviation
  double noise_scale = 1.0;
};

class Mpu9250 : public SpiSlave {
 public:
  Mpu9250(const VirtualClock &clock, uint64_t seed, const Mpu9250Params &params = {});
  void set_truth(const ImuTruth &truth) { truth_ = truth; }
  void power_on();  // registers to reset values, bias drawn once per part (kept)

  void set_wrong_id(int who_am_i) { wrong_id_ = who_am_i; }  // < 0: the real 0x71
  void set_stuck(bool stuck) { stuck_ = stuck; }
  void set_saturated(bool saturated) { saturated_ = saturated; }

  void select(uint64_t now) override;
  void deselect(uint64_t now) override;
  uint8_t exchange(uint8_t mosi, const SpiLine &line, uint64_t now) override;

  uint64_t mode_errors() const { return mode_errors_; }
  uint64_t sck_violations() const { return sck_violations_; }
  uint8_t reg(uint8_t address) const { return regs_[address & 0x7F]; }

 private:
  void reset_registers();
  void restart_sample_grid();
  double output_rate_hz() const;
  double gyro_bandwidth_hz() const;
  double accel_bandwidth_hz() const;
  void update_samples(uint64_t now);
  void make_sample(double dt_s, double alpha_gyro, double alpha_accel);
  uint8_t read_reg(uint8_t address);
  void write_reg(uint8_t address, uint8_t value);

  const VirtualClock &clock_;
  Prng prng_;
  Mpu9250Params params_;
  ImuTruth truth_;
  std::array<uint8_t, 128> regs_{};
  std::array<uint8_t, 14> data_{};  // ACCEL_XOUT_H .. GYRO_ZOUT_L as the part shows them
  std::array<double, 3> accel_bias_g_{}, gyro_bias_dps_{}, accel_tc_{}, gyro_tc_{};
  std::array<double, 3> accel_lp_g_{}, gyro_lp_dps_{};
  double clock_factor_ = 1.0;
  uint64_t sample_index_ = 0;  // samples produced since the rate was last set
  uint64_t rate_anchor_ = 0;   // cycle from which samples are counted
  double rate_hz_ = 0.0;
  bool filter_primed_ = false;
  bool data_ready_ = false;
  int wrong_id_ = -1;
  bool stuck_ = false, saturated_ = false;
  // SPI transaction state
  bool selected_ = false, first_byte_ = true, reading_ = false;
  uint8_t address_ = 0;
  uint64_t mode_errors_ = 0, sck_violations_ = 0;
};

}  // namespace sf::emu
