#include "candump.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace sf::emu::runner {

std::string candump_line(const CanFdFrame& f, const std::string& iface) {
  char head[64];
  std::snprintf(head, sizeof head, "(%llu.%06llu) %s %03X", static_cast<unsigned long long>(f.t_ns / 1000000000ull),
                static_cast<unsigned long long>(f.t_ns / 1000ull % 1000000ull), iface.c_str(), f.id);
  std::string line(head);
  if (f.flags & kCanFdFlagFdf) {
    char flags[4];
    std::snprintf(flags, sizeof flags, "##%X", f.flags & (kCanFdFlagBrs | kCanFdFlagEsi));
    line += flags;
  } else {
    line += "#";
  }
  static const char* hex = "0123456789ABCDEF";
  for (unsigned i = 0; i < f.len; ++i) {
    line += hex[f.data[i] >> 4];
    line += hex[f.data[i] & 0xF];
  }
  return line;
}

std::optional<CanFdFrame> parse_candump(const std::string& text, std::string& error) {
  CanFdFrame f;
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
  char* end = nullptr;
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
    f.flags = static_cast<uint8_t>(kCanFdFlagFdf | (std::strtoul(s.substr(data + 1, 1).c_str(), nullptr, 16) & 3u));
    data += 2;
  }
  const std::string hexdata = s.substr(data);
  if (hexdata.size() % 2 != 0 || hexdata.size() / 2 > ((f.flags & kCanFdFlagFdf) ? 64u : 8u)) {
    error = "data must be whole bytes, at most 8 (classic) or 64 (FD)";
    return std::nullopt;
  }
  static const unsigned kFdLengths[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  bool valid_len = false;
  for (unsigned l : kFdLengths) valid_len = valid_len || l == hexdata.size() / 2;
  if (!valid_len) {
    error = "CAN FD length must be 0-8, 12, 16, 20, 24, 32, 48 or 64 bytes";
    return std::nullopt;
  }
  for (size_t i = 0; i < hexdata.size(); i += 2) {
    if (!std::isxdigit(static_cast<unsigned char>(hexdata[i])) || !std::isxdigit(static_cast<unsigned char>(hexdata[i + 1]))) {
      error = "data must be hex digits";
      return std::nullopt;
    }
    f.data[i / 2] = static_cast<uint8_t>(std::strtoul(hexdata.substr(i, 2).c_str(), nullptr, 16));
  }
  f.len = static_cast<uint8_t>(hexdata.size() / 2);
  return f;
}

}  // namespace sf::emu::runner
