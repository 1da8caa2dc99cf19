#include "mpu9250.hpp"

#include <algorithm>
#include <cmath>

namespace sf::emu {

namespace {
constexpr double kG = 9.80665;
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr uint8_t kWhoAmI = 0x75, kPwrMgmt1 = 0x6B, kUserCtrl = 0x6A, kIntStatus = 0x3A;
constexpr uint8_t kConfig = 0x1A, kGyroConfig = 0x1B, kAccelConfig = 0x1C, kAccelConfig2 = 0x1D;
constexpr uint8_t kSmplrtDiv = 0x19, kDataFirst = 0x3B, kDataLast = 0x48;
constexpr double kGyroBandwidthHz[8] = {250, 184, 92, 41, 20, 10, 5, 3600};
constexpr double kAccelBandwidthHz[8] = {218.1, 218.1, 99, 44.8, 21.2, 10.2, 5.05, 420};
constexpr double kRegisterSckMaxHz = 1.0e6;                      // datasheet: 1 MHz for register access
constexpr double kGyroLsbPerDps[4] = {131.0, 65.5, 32.8, 16.4};  // datasheet sensitivity per FS_SEL

int16_t quantise(double lsb) {
  const double r = std::round(lsb);
  return static_cast<int16_t>(std::clamp(r, -32768.0, 32767.0));
}
}  // namespace

Mpu9250::Mpu9250(const VirtualClock &clock, uint64_t seed, const Mpu9250Params &params)
    : clock_(clock), prng_(seed), params_(params) {
  for (int i = 0; i < 3; ++i) {
    accel_bias_g_[i] = prng_.symmetric(params_.accel_bias_g);
    gyro_bias_dps_[i] = prng_.symmetric(params_.gyro_bias_dps);
    accel_tc_[i] = prng_.symmetric(params_.accel_bias_tempco_g_per_c);
    gyro_tc_[i] = prng_.symmetric(params_.gyro_bias_tempco_dps_per_c);
  }
  clock_factor_ = 1.0 + prng_.symmetric(params_.sample_clock_error);
  power_on();
}

void Mpu9250::power_on() { reset_registers(); }

void Mpu9250::reset_registers() {
  regs_.fill(0);
  regs_[kWhoAmI] = 0x71;
  regs_[kPwrMgmt1] = 0x01;
  data_.fill(0);
  filter_primed_ = false;
  data_ready_ = false;
  restart_sample_grid();
}

void Mpu9250::restart_sample_grid() {
  // The sample clock runs from reset and restarts when its divider or filter mode changes.
  rate_hz_ = output_rate_hz() * clock_factor_;
  rate_anchor_ = clock_.cycles;
  sample_index_ = 0;
}

double Mpu9250::output_rate_hz() const {
  if (regs_[kGyroConfig] & 3u) return 32000.0;  // FCHOICE_B != 0: DLPF bypassed
  const unsigned cfg = regs_[kConfig] & 7u;
  if (cfg == 0 || cfg == 7) return 8000.0;
  return 1000.0 / (1.0 + regs_[kSmplrtDiv]);
}

double Mpu9250::gyro_bandwidth_hz() const {
  if (regs_[kGyroConfig] & 1u) return 8800.0;
  if (regs_[kGyroConfig] & 2u) return 3600.0;
  return kGyroBandwidthHz[regs_[kConfig] & 7u];
}

double Mpu9250::accel_bandwidth_hz() const {
  if (regs_[kAccelConfig2] & 8u) return 1046.0;  // ACCEL_FCHOICE_B
  return kAccelBandwidthHz[regs_[kAccelConfig2] & 7u];
}

void Mpu9250::make_sample(double dt_s, double alpha_gyro, double alpha_accel) {
  const double noise = params_.noise_scale;
  const double sigma_a = noise * params_.accel_noise_g_per_rthz * std::sqrt(M_PI / 2 * accel_bandwidth_hz());
  const double sigma_g = noise * params_.gyro_noise_dps_per_rthz * std::sqrt(M_PI / 2 * gyro_bandwidth_hz());
  const double dtemp = truth_.temperature_c - 25.0;
  const double accel_lsb = 16384.0 / (1u << ((regs_[kAccelConfig] >> 3) & 3u));
  const double gyro_lsb = kGyroLsbPerDps[(regs_[kGyroConfig] >> 3) & 3u];
  int16_t out[7];
  for (int i = 0; i < 3; ++i) {
    const double a = truth_.specific_force_mps2[i] / kG + accel_bias_g_[i] + accel_tc_[i] * dtemp;
    const double w = truth_.angular_rate_radps[i] * kRadToDeg + gyro_bias_dps_[i] + gyro_tc_[i] * dtemp;
    accel_lp_g_[i] = filter_primed_ ? accel_lp_g_[i] + alpha_accel * (a - accel_lp_g_[i]) : a;
    gyro_lp_dps_[i] = filter_primed_ ? gyro_lp_dps_[i] + alpha_gyro * (w - gyro_lp_dps_[i]) : w;
    out[i] = quantise((accel_lp_g_[i] + sigma_a * prng_.gaussian()) * accel_lsb);
    out[4 + i] = quantise((gyro_lp_dps_[i] + sigma_g * prng_.gaussian()) * gyro_lsb);
    accel_bias_g_[i] += noise * params_.accel_bias_walk_g_per_rts * std::sqrt(dt_s) * prng_.gaussian();
    gyro_bias_dps_[i] += noise * params_.gyro_bias_walk_dps_per_rts * std::sqrt(dt_s) * prng_.gaussian();
  }
  // TEMP_degC = TEMP_OUT / 333.87 + 21 (RoomTemp_Offset = 0)
  out[3] = quantise((truth_.temperature_c - 21.0) * 333.87 + noise * 2.0 * prng_.gaussian());
  filter_primed_ = true;
  if (saturated_) {
    for (int i : {0, 1, 2, 4, 5, 6}) out[i] = 32767;
  }
  if (stuck_) return;
  for (int i = 0; i < 7; ++i) {
    data_[2 * i] = static_cast<uint8_t>(static_cast<uint16_t>(out[i]) >> 8);
    data_[2 * i + 1] = static_cast<uint8_t>(out[i]);
  }
  data_ready_ = true;
}

void Mpu9250::update_samples(uint64_t now) {
  const double rate = rate_hz_;
  const auto due = static_cast<uint64_t>(static_cast<double>(now - rate_anchor_) / kCoreHz * rate);
  if (due <= sample_index_) return;
  const uint64_t pending = due - sample_index_;
  sample_index_ = due;
  if (regs_[kPwrMgmt1] & 0x40u) return;  // SLEEP: no conversions
  const double dt = 1.0 / rate;
  const double alpha_g = 1.0 - std::exp(-2.0 * M_PI * gyro_bandwidth_hz() * dt);
  const double alpha_a = 1.0 - std::exp(-2.0 * M_PI * accel_bandwidth_hz() * dt);
  // Only the newest sample is visible; after a long gap the filter has settled anyway, so at
  // most 32 samples are computed (the bias walk still covers the whole gap).
  const uint64_t steps = std::min<uint64_t>(pending, 32);
  const double step_dt = dt * static_cast<double>(pending) / static_cast<double>(steps);
  for (uint64_t k = 0; k < steps; ++k) make_sample(step_dt, alpha_g, alpha_a);
}

void Mpu9250::select(uint64_t now) {
  selected_ = true;
  first_byte_ = true;
  update_samples(now);  // the serial interface reads a consistent snapshot
}

void Mpu9250::deselect(uint64_t) { selected_ = false; }

uint8_t Mpu9250::read_reg(uint8_t a) {
  if (a == kWhoAmI) return wrong_id_ >= 0 ? static_cast<uint8_t>(wrong_id_) : 0x71;
  if (a >= kDataFirst && a <= kDataLast) return data_[a - kDataFirst];
  if (a == kIntStatus) {
    const uint8_t v = data_ready_ ? 1 : 0;  // RAW_DATA_RDY_INT, cleared by this read
    data_ready_ = false;
    return v;
  }
  if (a == 0x72 || a == 0x73 || a == 0x74) return 0;  // FIFO count and data: FIFO not enabled
  return regs_[a];
}

void Mpu9250::write_reg(uint8_t a, uint8_t v) {
  if (a == kWhoAmI || a == kIntStatus || (a >= kDataFirst && a <= 0x60) || a >= 0x72) return;
  if (a == kPwrMgmt1 && (v & 0x80u)) {
    reset_registers();  // H_RESET: every register to its default, the bit clears itself
    return;
  }
  if (a == kUserCtrl) v &= static_cast<uint8_t>(~0x07u);  // reset bits clear themselves
  if (a == kSmplrtDiv || a == kConfig || a == kGyroConfig) {
    update_samples(clock_.cycles);  // samples due at the old rate first
    const double old_rate = output_rate_hz();
    regs_[a] = v;
    if (output_rate_hz() != old_rate) restart_sample_grid();
    return;
  }
  regs_[a] = v;
}

uint8_t Mpu9250::exchange(uint8_t mosi, const SpiLine &line, uint64_t) {
  if (!selected_) return 0xFF;
  if (line.mode != 0 && line.mode != 3) {  // the part samples on the rising edge, idle either
    ++mode_errors_;
    return 0xFF;
  }
  if (first_byte_) {
    first_byte_ = false;
    reading_ = mosi & 0x80u;
    address_ = mosi & 0x7Fu;
    return 0x00;
  }
  const bool sensor_reg = address_ >= kIntStatus && address_ <= 0x60;
  if (!sensor_reg && line.sck_hz > kRegisterSckMaxHz * 1.05) ++sck_violations_;
  uint8_t out = 0x00;
  if (reading_) {
    out = read_reg(address_);
  } else {
    write_reg(address_, mosi);
  }
  address_ = static_cast<uint8_t>((address_ + 1) & 0x7Fu);
  return out;
}

}  // namespace sf::emu
