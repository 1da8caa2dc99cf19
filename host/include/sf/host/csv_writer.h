// A CSV file written from the 400 Hz loop: numbers are formatted as fixed-point integers into
// a fixed buffer written out in 64 KiB blocks (no heap, no stdio per row, one write() per
// ~100 ticks). Used by the command log and the estimate log.
#pragma once

#include <array>
#include <cstdio>
#include <string>

namespace sf::host {

class CsvBlockWriter {
 public:
  // Creates (truncates) the file and writes `header` (ending in a newline); throws
  // std::runtime_error naming the file (`what` says which log) when it cannot be written.
  CsvBlockWriter(const std::string &path, const std::string &header, const char *what);
  ~CsvBlockWriter();  // writes what is buffered
  CsvBlockWriter(const CsvBlockWriter &) = delete;
  CsvBlockWriter &operator=(const CsvBlockWriter &) = delete;

  void num(double v, int decimals);  // "nan" for a non-finite value
  void text(const char *s);
  void end_row();
  void flush();
  const std::string &path() const { return path_; }

 private:
  static constexpr size_t kBlock = 64 * 1024;
  static constexpr size_t kMaxRow = 4096;
  std::string path_;
  std::FILE *file_ = nullptr;
  std::array<char, kBlock + kMaxRow> buf_{};
  size_t used_ = 0;
};

}  // namespace sf::host
