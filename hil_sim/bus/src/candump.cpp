#include "sf/bus/candump.hpp"

#include <cctype>
#include <cinttypes>
#include <cstdlib>
#include <stdexcept>

namespace sf::bus {

std::string candump_line(const Frame &f, const std::string &iface, bool fd) {
  char head[64];
  const uint64_t sec = f.t_ns / 1'000'000'000u, usec = (f.t_ns / 1000u) % 1'000'000u;
  std::snprintf(head, sizeof head, "(%010" PRIu64 ".%06" PRIu64 ") ", sec, usec);
  char id[24];
  if (fd) {
    std::snprintf(id, sizeof id, " %03X##%X", f.id, f.flags & (kFlagBrs | kFlagEsi));
  } else {
    std::snprintf(id, sizeof id, " %03X#", f.id);
  }
  std::string line = head + iface + id;
  static const char *hex = "0123456789ABCDEF";
  for (unsigned i = 0; i < f.len; ++i) {
    line.push_back(hex[f.data[i] >> 4]);
    line.push_back(hex[f.data[i] & 0xF]);
  }
  line.push_back('\n');
  return line;
}

std::optional<Frame> parse_candump(const std::string &text, std::string &error) {
  Frame f;
  f.flags = 0;  // a classic frame unless the line says "##"
  std::string s = text;
  size_t pos = 0;
  if (!s.empty() && s[0] == '(') {
    const size_t close = s.find(')');
    if (close == std::string::npos) {
      error = "missing ')' after the timestamp";
      return std::nullopt;
    }
    const std::string t = s.substr(1, close - 1);
    const size_t dot = t.find('.');
    if (dot == std::string::npos || dot + 7 != t.size()) {
      error = "timestamp must be seconds.micros (6 digits)";
      return std::nullopt;
    }
    f.t_ns = std::strtoull(t.substr(0, dot).c_str(), nullptr, 10) * 1000000000ull +
             std::strtoull(t.substr(dot + 1).c_str(), nullptr, 10) * 1000ull;
    pos = s.find(' ', close + 2);  // skip the interface name
    if (pos == std::string::npos) {
      error = "missing interface or frame after the timestamp";
      return std::nullopt;
    }
    ++pos;
  }
  const size_t hash = s.find('#', pos);
  if (hash == std::string::npos || hash == pos) {
    error = "expected ID#DATA or ID##FDATA";
    return std::nullopt;
  }
  char *end = nullptr;
  f.id = static_cast<uint32_t>(std::strtoul(s.substr(pos, hash - pos).c_str(), &end, 16));
  if (*end != '\0' || f.id > 0x7FF) {
    error = "identifier must be 1-3 hex digits, at most 7FF";
    return std::nullopt;
  }
  size_t data = hash + 1;
  if (data < s.size() && s[data] == '#') {
    if (data + 1 >= s.size() || !std::isxdigit(static_cast<unsigned char>(s[data + 1]))) {
      error = "CAN FD frame needs a flags nibble after ##";
      return std::nullopt;
    }
    f.flags = static_cast<uint8_t>(kFlagFdf | (std::strtoul(s.substr(data + 1, 1).c_str(), nullptr, 16) & 3u));
    data += 2;
  }
  const std::string hexdata = s.substr(data);
  if (hexdata.size() % 2 != 0 || hexdata.size() / 2 > ((f.flags & kFlagFdf) ? 64u : 8u)) {
    error = "data must be whole bytes, at most 8 (classic) or 64 (FD)";
    return std::nullopt;
  }
  if (!valid_fd_length(static_cast<unsigned>(hexdata.size() / 2))) {
    error = "CAN FD length must be 0-8, 12, 16, 20, 24, 32, 48 or 64 bytes";
    return std::nullopt;
  }
  for (size_t i = 0; i < hexdata.size(); i += 2) {
    if (!std::isxdigit(static_cast<unsigned char>(hexdata[i])) ||
        !std::isxdigit(static_cast<unsigned char>(hexdata[i + 1]))) {
      error = "data must be hex digits";
      return std::nullopt;
    }
    f.data[i / 2] = static_cast<uint8_t>(std::strtoul(hexdata.substr(i, 2).c_str(), nullptr, 16));
  }
  f.len = static_cast<uint8_t>(hexdata.size() / 2);
  return f;
}

CandumpWriter::CandumpWriter(const std::string &path, std::string iface)
    : file_(std::fopen(path.c_str(), "w")), iface_(std::move(iface)) {
  if (!file_) throw std::runtime_error("cannot write candump log " + path);
}

CandumpWriter::~CandumpWriter() {
  if (file_) std::fclose(file_);
}

void CandumpWriter::write(const Frame &frame) {
  const std::string line = candump_line(frame, iface_);
  std::fwrite(line.data(), 1, line.size(), file_);
}

}  // namespace sf::bus
