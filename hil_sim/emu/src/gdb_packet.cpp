#include "gdb_packet.hpp"

namespace sf::emu::gdb {

namespace {
int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
constexpr char kHex[] = "0123456789abcdef";
bool needs_escape(char c) { return c == '$' || c == '#' || c == '}' || c == '*'; }
}  // namespace

PacketReader::Event PacketReader::feed(uint8_t byte) {
  const char c = static_cast<char>(byte);
  switch (state_) {
    case State::idle:
      if (c == '$') {
        payload_.clear();
        sum_ = 0;
        overflow_ = false;
        state_ = State::body;
        return Event::none;
      }
      if (byte == 0x03) return Event::interrupt;
      if (c == '+') return Event::ack;
      if (c == '-') return Event::nack;
      return Event::none;  // line noise between packets is ignored, as GDB's stubs do
    case State::body:
      if (c == '#') {
        state_ = State::checksum_hi;
        return Event::none;
      }
      if (c == '$') {  // a new packet starts: the unfinished one is lost
        payload_.clear();
        sum_ = 0;
        overflow_ = false;
        return Event::none;
      }
      sum_ = static_cast<uint8_t>(sum_ + byte);
      if (payload_.size() < kMaxPacket)
        payload_.push_back(c);
      else
        overflow_ = true;
      return Event::none;
    case State::checksum_hi: {
      const int d = hex_digit(c);
      if (d < 0) {
        state_ = State::idle;
        return Event::bad_checksum;
      }
      received_ = static_cast<uint8_t>(d << 4);
      state_ = State::checksum_lo;
      return Event::none;
    }
    case State::checksum_lo: {
      state_ = State::idle;
      const int d = hex_digit(c);
      if (d < 0 || static_cast<uint8_t>(received_ | d) != sum_) return Event::bad_checksum;
      return overflow_ ? Event::overflow : Event::packet;
    }
  }
  return Event::none;
}

std::string escape_binary(std::string_view raw) {
  std::string out;
  out.reserve(raw.size());
  for (char c : raw) {
    if (needs_escape(c)) {
      out.push_back('}');
      out.push_back(static_cast<char>(c ^ 0x20));
    } else {
      out.push_back(c);
    }
  }
  return out;
}

bool unescape_binary(std::string_view escaped, std::string &raw) {
  raw.clear();
  for (size_t i = 0; i < escaped.size(); ++i) {
    if (escaped[i] != '}') {
      raw.push_back(escaped[i]);
      continue;
    }
    if (++i == escaped.size()) return false;
    raw.push_back(static_cast<char>(escaped[i] ^ 0x20));
  }
  return true;
}

std::string frame(std::string_view payload) {
  const std::string body = escape_binary(payload);
  uint8_t sum = 0;
  for (char c : body) sum = static_cast<uint8_t>(sum + static_cast<uint8_t>(c));
  std::string out;
  out.reserve(body.size() + 4);
  out.push_back('$');
  out += body;
  out.push_back('#');
  out.push_back(kHex[sum >> 4]);
  out.push_back(kHex[sum & 0xF]);
  return out;
}

std::string to_hex(const uint8_t *bytes, size_t n) {
  std::string out(2 * n, '0');
  for (size_t i = 0; i < n; ++i) {
    out[2 * i] = kHex[bytes[i] >> 4];
    out[2 * i + 1] = kHex[bytes[i] & 0xF];
  }
  return out;
}

std::string to_hex(std::string_view text) {
  return to_hex(reinterpret_cast<const uint8_t *>(text.data()), text.size());
}

bool from_hex(std::string_view hex, std::vector<uint8_t> &bytes) {
  bytes.clear();
  if (hex.size() % 2) return false;
  for (size_t i = 0; i < hex.size(); i += 2) {
    const int hi = hex_digit(hex[i]), lo = hex_digit(hex[i + 1]);
    if (hi < 0 || lo < 0) return false;
    bytes.push_back(static_cast<uint8_t>(hi << 4 | lo));
  }
  return true;
}

bool parse_hex(std::string_view hex, uint64_t &value) {
  if (hex.empty() || hex.size() > 16) return false;
  value = 0;
  for (char c : hex) {
    const int d = hex_digit(c);
    if (d < 0) return false;
    value = value << 4 | static_cast<uint64_t>(d);
  }
  return true;
}

}  // namespace sf::emu::gdb
