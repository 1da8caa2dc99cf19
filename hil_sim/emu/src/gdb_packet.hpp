// The GDB remote serial protocol's framing: "$payload#cs" packets (cs = payload byte sum mod
// 256, two hex digits), '+'/'-' acknowledgements, the 0x03 interrupt byte, and the binary
// escaping ('}' then byte ^ 0x20) of X packets and qXfer replies. No I/O here: the server
// feeds received bytes into PacketReader and writes what frame() returns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sf::emu::gdb {

// Longest payload accepted (advertised to GDB as PacketSize); longer packets are refused.
constexpr size_t kMaxPacket = 0x4000;

class PacketReader {
 public:
  enum class Event {
    none,          // byte consumed, nothing complete yet
    packet,        // a packet with a good checksum: payload()
    bad_checksum,  // a complete packet whose checksum is wrong (answer '-')
    overflow,      // a packet longer than kMaxPacket (answer '-', it is dropped)
    interrupt,     // 0x03 outside a packet (Ctrl-C)
    ack,           // '+'
    nack,          // '-': resend the last reply
  };
  Event feed(uint8_t byte);
  const std::string &payload() const { return payload_; }

 private:
  enum class State { idle, body, checksum_hi, checksum_lo };
  State state_ = State::idle;
  std::string payload_;
  uint8_t sum_ = 0, received_ = 0;
  bool overflow_ = false;
};

// "$" + payload (escaped: '$', '#', '}' and '*' never appear raw) + "#" + checksum.
std::string frame(std::string_view payload);
// The escaping the protocol uses for binary data, and its inverse (false: dangling '}').
std::string escape_binary(std::string_view raw);
bool unescape_binary(std::string_view escaped, std::string &raw);

std::string to_hex(const uint8_t *bytes, size_t n);
std::string to_hex(std::string_view text);
// Even number of hex digits, nothing else; false otherwise.
bool from_hex(std::string_view hex, std::vector<uint8_t> &bytes);
// A non-empty run of hex digits that fits 64 bits; false otherwise.
bool parse_hex(std::string_view hex, uint64_t &value);

}  // namespace sf::emu::gdb
