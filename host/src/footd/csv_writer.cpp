#include "sf/host/csv_writer.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace sf::host {

CsvBlockWriter::CsvBlockWriter(const std::string &path, const std::string &header, const char *what)
    : path_(path), file_(std::fopen(path.c_str(), "w")) {
  if (file_ == nullptr) {
    throw std::runtime_error(std::string("cannot write the ") + what + " " + path + ": " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IONBF, 0);  // this class buffers
  std::fwrite(header.data(), 1, header.size(), file_);
}
CsvBlockWriter::~CsvBlockWriter() {
  flush();
  std::fclose(file_);
}

void CsvBlockWriter::flush() {
  if (used_ > 0) std::fwrite(buf_.data(), 1, used_, file_);
  used_ = 0;
}

void CsvBlockWriter::num(double v, int decimals) {
  // Fixed point through integers: ~80 numbers per tick at a few ns each, where
  // std::to_chars on doubles costs ~100 ns a number (the tick budget is 2.5 ms, its
  // compute ~50-200 us; the log must not show in it).
  static constexpr uint64_t kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000};
  char *p = buf_.data() + used_;
  const int d = std::clamp(decimals, 0, 6);
  const double scaled = v * static_cast<double>(kPow10[d]);
  if (!std::isfinite(scaled) || std::fabs(scaled) > 9e15) {  // NaN, or beyond any force here
    std::memcpy(p, "nan,", 4);
    used_ += 4;
    return;
  }
  const long long q = std::llround(scaled);
  if (q < 0) *p++ = '-';
  const uint64_t a = q < 0 ? static_cast<uint64_t>(-q) : static_cast<uint64_t>(q);
  p = std::to_chars(p, p + 20, a / kPow10[d]).ptr;
  if (d > 0) {
    *p = '.';
    uint64_t frac = a % kPow10[d];
    for (int k = d; k > 0; --k) {
      p[k] = static_cast<char>('0' + frac % 10);
      frac /= 10;
    }
    p += d + 1;
  }
  *p++ = ',';
  used_ = static_cast<size_t>(p - buf_.data());
}

void CsvBlockWriter::text(const char *s) {
  const size_t n = std::strlen(s);
  std::memcpy(buf_.data() + used_, s, n);
  buf_[used_ + n] = ',';
  used_ += n + 1;
}

void CsvBlockWriter::end_row() {
  buf_[used_ - 1] = '\n';  // the last field's separator
  if (used_ >= kBlock) flush();
}

}  // namespace sf::host
