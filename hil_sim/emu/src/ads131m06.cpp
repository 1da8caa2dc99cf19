#include "ads131m06.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "crc.hpp"

namespace sf::emu {

namespace {
constexpr unsigned kChannels = 6;
constexpr unsigned kRegId = 0x00, kRegStatus = 0x01, kRegMode = 0x02, kRegClock = 0x03;
constexpr unsigned kRegGain1 = 0x04, kRegGain2 = 0x05, kRegCfg = 0x06, kRegMapCrc = 0x3E;
constexpr unsigned kRegLast = 0x3F;
constexpr uint16_t kModeRxCrcEn = 1u << 12, kModeCrcType = 1u << 11, kModeReset = 1u << 10;
constexpr uint16_t kResetAck = 0xFF26;  // 0xFF20 | channel count
constexpr unsigned kOsr[8] = {128, 256, 512, 1024, 2048, 4096, 8192, 16256};
constexpr double kFullScaleCode = 8388608.0;  // 2^23
unsigned ch_base(unsigned ch) { return 0x09 + 5 * ch; }

// Inverse of a 6x6 matrix by Gauss-Jordan with partial pivoting; false when singular.
bool invert6(const std::array<double, 36> &m, std::array<double, 36> &inv) {
  double a[6][12];
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      a[r][c] = m[r * 6 + c];
      a[r][c + 6] = r == c ? 1.0 : 0.0;
    }
  }
  for (int col = 0; col < 6; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 6; ++r) {
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    }
    if (std::fabs(a[pivot][col]) < 1e-12) return false;
    std::swap(a[col], a[pivot]);
    const double p = a[col][col];
    for (double &v : a[col]) v /= p;
    for (int r = 0; r < 6; ++r) {
      if (r == col) continue;
      const double f = a[r][col];
      for (int c = 0; c < 12; ++c) a[r][c] -= f * a[col][c];
    }
  }
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) inv[r * 6 + c] = a[r][c + 6];
  }
  return true;
}
}  // namespace

Ads131m06::Ads131m06(const VirtualClock &clock, uint64_t seed, const Ads131m06Params &params)
    : clock_(clock), prng_(seed), params_(params) {
  for (auto &e : offset_err_) e = prng_.symmetric(params_.offset_error);
  clkin_factor_ = 1.0 + prng_.symmetric(params_.clkin_error);
  std::array<double, 36> identity{};
  for (int i = 0; i < 6; ++i) identity[i * 6 + i] = 1.0;
  c_inv_ = identity;
  power_on();
}

void Ads131m06::set_calibration(const std::array<double, 36> &c, const std::array<double, 6> &x0) {
  if (!invert6(c, c_inv_)) throw std::invalid_argument("ADS131M06 model: calibration matrix is singular");
  x0_ = x0;
}

void Ads131m06::power_on() { reset_device(clock_.cycles); }

void Ads131m06::reset_device(uint64_t now) {
  regs_.fill(0);
  regs_[kRegId] = 0x2600;
  regs_[kRegMode] = 0x0510;   // RESET flag set, 24-bit words, SPI timeout on
  regs_[kRegClock] = 0x3F0E;  // all channels on, OSR 1024, high resolution
  regs_[kRegCfg] = 0x0600;
  for (unsigned ch = 0; ch < kChannels; ++ch) regs_[ch_base(ch) + 3] = 0x8000;  // GCAL = 1.0
  response_ = kResetAck;
  response_is_status_ = false;
  multi_read_count_ = 0;
  locked_ = standby_ = crc_err_ = false;
  restart_conversions(now);
}

void Ads131m06::restart_conversions(uint64_t now) {
  grid_anchor_ = now;
  read_index_ = computed_index_ = 0;
}

unsigned Ads131m06::word_bytes() const {
  const unsigned wl = (regs_[kRegMode] >> 8) & 3u;
  return wl == 0 ? 2 : wl == 1 ? 3 : 4;
}

uint64_t Ads131m06::conversion_cycles() const {
  const double f_mod = params_.clkin_hz * clkin_factor_ / 2.0;
  const double period_s = kOsr[(regs_[kRegClock] >> 2) & 7u] / f_mod;
  return static_cast<uint64_t>(period_s * kCoreHz + 0.5);
}

uint64_t Ads131m06::latest_conversion(uint64_t now) const {
  if (in_reset_ || standby_ || now < grid_anchor_) return read_index_;
  return (now - grid_anchor_) / conversion_cycles();
}

bool Ads131m06::drdy_low(uint64_t now) const { return latest_conversion(now) > read_index_; }

void Ads131m06::sync_reset_pin(bool level, uint64_t now) {
  if (!level) {
    in_reset_ = true;
    reset_pin_low_at_ = now;
    return;
  }
  if (!in_reset_) return;
  in_reset_ = false;
  const double low_s = static_cast<double>(now - reset_pin_low_at_) / kCoreHz;
  if (low_s * params_.clkin_hz >= 2048.0) {
    reset_device(now);
  } else {
    restart_conversions(now);  // short pulse: SYNC
  }
}

void Ads131m06::compute_codes() {
  if (stuck_) return;
  const double noise = params_.noise_scale * params_.noise_code_rms;
  for (unsigned ch = 0; ch < kChannels; ++ch) {
    double x = x0_[ch] + offset_err_[ch];
    for (unsigned j = 0; j < 6; ++j) x += c_inv_[ch * 6 + j] * wrench_[j];
    const uint16_t gain_reg = ch < 4 ? regs_[kRegGain1] : regs_[kRegGain2];
    const unsigned pga = (gain_reg >> (4 * (ch % 4))) & 7u;
    double code = x * static_cast<double>(1u << pga) * kFullScaleCode + noise * prng_.gaussian();
    const unsigned b = ch_base(ch);
    const int32_t ocal =
        static_cast<int32_t>((static_cast<uint32_t>(regs_[b + 1]) << 16 | (regs_[b + 2] & 0xFF00u))) >> 8;
    const uint32_t gcal = static_cast<uint32_t>(regs_[b + 3]) << 8 | (regs_[b + 4] >> 8);
    code = (code - ocal) * (gcal / kFullScaleCode);
    if (saturated_) code = kFullScaleCode;
    const bool enabled = (regs_[kRegClock] >> (8 + ch)) & 1u;
    codes_[ch] = enabled ? static_cast<int32_t>(std::clamp(std::round(code), -kFullScaleCode, kFullScaleCode - 1)) : 0;
  }
}

uint16_t Ads131m06::status() const {
  const uint16_t mode = regs_[kRegMode];
  return static_cast<uint16_t>((locked_ ? 1u << 15 : 0u) | (crc_err_ ? 1u << 12 : 0u) |
                               (mode & (kModeCrcType | kModeReset | 0x0300u)));
}

uint16_t Ads131m06::frame_crc(const uint8_t *data, size_t len) const {
  return (regs_[kRegMode] & kModeCrcType) ? crc16_ansi(data, len) : crc16_ccitt(data, len);
}

void Ads131m06::put_word16(uint16_t value) {
  out_.push_back(static_cast<uint8_t>(value >> 8));
  out_.push_back(static_cast<uint8_t>(value));
  for (unsigned i = 2; i < frame_word_bytes_; ++i) out_.push_back(0);
}

void Ads131m06::put_word24(int32_t code) {
  const auto u = static_cast<uint32_t>(code);
  if (frame_word_bytes_ == 2) {
    put_word16(static_cast<uint16_t>(u >> 8));
    return;
  }
  if (frame_word_bytes_ == 4 && ((regs_[kRegMode] >> 8) & 3u) == 3u) {
    out_.push_back(code < 0 ? 0xFF : 0x00);  // WLENGTH 11: sign-extended to 32 bit
  }
  out_.push_back(static_cast<uint8_t>(u >> 16));
  out_.push_back(static_cast<uint8_t>(u >> 8));
  out_.push_back(static_cast<uint8_t>(u));
  if (frame_word_bytes_ == 4 && ((regs_[kRegMode] >> 8) & 3u) == 2u) out_.push_back(0);
}

void Ads131m06::select(uint64_t now) {
  selected_ = true;
  out_.clear();
  in_.clear();
  out_pos_ = 0;
  if (in_reset_) return;
  frame_word_bytes_ = word_bytes();
  const uint64_t latest = latest_conversion(now);
  const bool fresh = latest > read_index_;
  if (fresh && latest != computed_index_) {
    compute_codes();
    computed_index_ = latest;
  }
  uint16_t drdy_bits = 0;
  if (fresh) {
    drdy_bits = static_cast<uint16_t>((regs_[kRegClock] >> 8) & 0x3Fu);
    read_index_ = latest;  // the data of this conversion are shifted out in this frame
  }
  if (multi_read_count_ > 0) {
    put_word16(response_);
    for (int i = 0; i < multi_read_count_; ++i) {
      const unsigned a = (multi_read_address_ + i) & kRegLast;
      put_word16(a == kRegStatus ? status() : regs_[a]);
    }
    multi_read_count_ = 0;
  } else {
    put_word16(response_is_status_ ? static_cast<uint16_t>(status() | drdy_bits) : response_);
    for (unsigned ch = 0; ch < kChannels; ++ch) put_word24(codes_[ch]);
  }
  uint16_t crc = frame_crc(out_.data(), out_.size());
  if (prng_.chance(crc_error_rate_)) {
    crc ^= static_cast<uint16_t>(1u << (prng_.next() % 16));
    ++crc_errors_;
  }
  put_word16(crc);
  response_ = 0;
  response_is_status_ = true;  // unless this frame's command says otherwise
}

uint8_t Ads131m06::exchange(uint8_t mosi, const SpiLine &line, uint64_t) {
  if (!selected_ || in_reset_) return 0x00;
  if (line.mode != 1) {  // CPOL = 0, CPHA = 1 only
    ++mode_errors_;
    return 0xFF;
  }
  in_.push_back(mosi);
  return out_pos_ < out_.size() ? out_[out_pos_++] : 0x00;
}

void Ads131m06::deselect(uint64_t now) {
  if (!selected_) return;
  selected_ = false;
  if (!in_reset_) execute(now);
}

void Ads131m06::execute(uint64_t now) {
  const unsigned wb = frame_word_bytes_;
  if (in_.size() < wb) return;  // no complete command word: nothing happens
  const uint16_t cmd = static_cast<uint16_t>(in_[0] << 8 | in_[1]);
  const bool is_wreg = (cmd & 0xE000u) == 0x6000u, is_rreg = (cmd & 0xE000u) == 0xA000u;
  const unsigned count = (cmd & 0x7Fu) + 1;
  const unsigned address = (cmd >> 7) & kRegLast;
  const unsigned data_words = is_wreg ? count : 0;
  if (regs_[kRegMode] & kModeRxCrcEn) {
    const size_t covered = wb * (1 + data_words);
    if (in_.size() < covered + 2) return;
    const uint16_t got = static_cast<uint16_t>(in_[covered] << 8 | in_[covered + 1]);
    if (got != frame_crc(in_.data(), covered)) {
      crc_err_ = true;  // the command is not executed; STATUS reports it
      return;
    }
  } else if (in_.size() < wb * (1 + data_words)) {
    return;
  }
  crc_err_ = false;
  if (locked_ && cmd != 0x0000 && cmd != 0x0655 && !is_rreg) return;
  if (cmd == 0x0011) {
    reset_device(now);
    return;
  }
  switch (cmd) {
    case 0x0000: return;  // NULL: STATUS next
    case 0x0022:
      standby_ = true;
      response_ = cmd;
      response_is_status_ = false;
      return;
    case 0x0033:
      if (standby_) restart_conversions(now);
      standby_ = false;
      response_ = cmd;
      response_is_status_ = false;
      return;
    case 0x0555:
      locked_ = true;
      response_ = cmd;
      response_is_status_ = false;
      return;
    case 0x0655:
      locked_ = false;
      response_ = cmd;
      response_is_status_ = false;
      return;
    default: break;
  }
  if (is_rreg) {
    response_is_status_ = false;
    if (count == 1) {
      response_ = address == kRegStatus ? status() : regs_[address];
    } else {
      response_ = static_cast<uint16_t>(0xE000u | (address << 7) | (count - 1));
      multi_read_count_ = static_cast<int>(count);
      multi_read_address_ = address;
    }
    return;
  }
  if (is_wreg) {
    for (unsigned i = 0; i < count; ++i) {
      const unsigned a = (address + i) & kRegLast;
      const size_t at = wb * (1 + i);
      const uint16_t v = static_cast<uint16_t>(in_[at] << 8 | in_[at + 1]);
      if (a == kRegId || a == kRegStatus || a == kRegMapCrc) continue;           // read-only
      if (a == kRegClock && ((v ^ regs_[a]) & 0x1Cu)) restart_conversions(now);  // OSR change
      regs_[a] = a == kRegMode ? static_cast<uint16_t>((regs_[a] & kModeReset & v) | (v & ~kModeReset & 0x3F1Fu)) : v;
    }
    response_ = static_cast<uint16_t>(0x4000u | (address << 7) | (count - 1));
    response_is_status_ = false;
  }
}

}  // namespace sf::emu
