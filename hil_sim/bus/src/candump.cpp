#include "sf/bus/candump.hpp"

#include <cinttypes>
#include <stdexcept>

namespace sf::bus {

std::string candump_line(const Frame& f, const std::string& iface) {
  char head[64];
  const uint64_t sec = f.t_ns / 1'000'000'000u, usec = (f.t_ns / 1000u) % 1'000'000u;
  std::snprintf(head, sizeof head, "(%010" PRIu64 ".%06" PRIu64 ") ", sec, usec);
  char id[24];
  std::snprintf(id, sizeof id, " %03X##%X", f.id, f.flags & (kFlagBrs | kFlagEsi));
  std::string line = head + iface + id;
  static const char* hex = "0123456789ABCDEF";
  for (unsigned i = 0; i < f.len; ++i) {
    line.push_back(hex[f.data[i] >> 4]);
    line.push_back(hex[f.data[i] & 0xF]);
  }
  line.push_back('\n');
  return line;
}

CandumpWriter::CandumpWriter(const std::string& path, std::string iface)
    : file_(std::fopen(path.c_str(), "w")), iface_(std::move(iface)) {
  if (!file_) throw std::runtime_error("cannot write candump log " + path);
}

CandumpWriter::~CandumpWriter() {
  if (file_) std::fclose(file_);
}

void CandumpWriter::write(const Frame& frame) {
  const std::string line = candump_line(frame, iface_);
  std::fwrite(line.data(), 1, line.size(), file_);
}

}  // namespace sf::bus
