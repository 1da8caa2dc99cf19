// The GDB remote protocol codec: framing, checksums, acknowledgements, Ctrl-C, escaping and
// the hex helpers, including what a broken or hostile client sends.
#include <gtest/gtest.h>

#include "gdb_packet.hpp"

namespace sf::emu::gdb {
namespace {

std::vector<PacketReader::Event> feed(PacketReader &r, const std::string &bytes) {
  std::vector<PacketReader::Event> events;
  for (char c : bytes) {
    const auto e = r.feed(static_cast<uint8_t>(c));
    if (e != PacketReader::Event::none) events.push_back(e);
  }
  return events;
}

TEST(GdbPacket, FrameHasChecksumOfPayload) {
  EXPECT_EQ(frame("OK"), "$OK#9a");
  EXPECT_EQ(frame(""), "$#00");
  EXPECT_EQ(frame("qSupported"), "$qSupported#37");
}

TEST(GdbPacket, ReaderReturnsGoodPacketsAndAcks) {
  PacketReader r;
  const auto events = feed(r, "+$qSupported:multiprocess+#c6-");
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0], PacketReader::Event::ack);
  EXPECT_EQ(events[1], PacketReader::Event::packet);
  EXPECT_EQ(events[2], PacketReader::Event::nack);
  EXPECT_EQ(r.payload(), "qSupported:multiprocess+");
}

TEST(GdbPacket, BadChecksumIsReportedAndTheNextPacketStillParses) {
  PacketReader r;
  EXPECT_EQ(feed(r, "$g#00"), std::vector<PacketReader::Event>{PacketReader::Event::bad_checksum});
  EXPECT_EQ(feed(r, "$g#zz"), std::vector<PacketReader::Event>{PacketReader::Event::bad_checksum});
  EXPECT_EQ(feed(r, "$g#6z"), std::vector<PacketReader::Event>{PacketReader::Event::bad_checksum});
  EXPECT_EQ(feed(r, "$g#67"), std::vector<PacketReader::Event>{PacketReader::Event::packet});
  EXPECT_EQ(r.payload(), "g");
}

TEST(GdbPacket, InterruptOnlyOutsidePackets) {
  PacketReader r;
  EXPECT_EQ(feed(r, "\x03"), std::vector<PacketReader::Event>{PacketReader::Event::interrupt});
  // Noise between packets is ignored; a '$' inside a packet restarts it.
  EXPECT_EQ(feed(r, "xyz$m0,4$g#67"), std::vector<PacketReader::Event>{PacketReader::Event::packet});
  EXPECT_EQ(r.payload(), "g");
}

TEST(GdbPacket, OverlongPacketIsRefusedNotStored) {
  PacketReader r;
  std::string body(kMaxPacket + 10, 'a');
  uint8_t sum = 0;
  for (char c : body) sum = static_cast<uint8_t>(sum + c);
  char cs[3];
  std::snprintf(cs, sizeof cs, "%02x", sum);
  EXPECT_EQ(feed(r, "$" + body + "#" + cs), std::vector<PacketReader::Event>{PacketReader::Event::overflow});
  EXPECT_LE(r.payload().size(), kMaxPacket);
}

TEST(GdbPacket, BinaryEscapingRoundTrips) {
  const std::string raw = std::string("a$b#c}d*e\0f", 11);
  const std::string escaped = escape_binary(raw);
  EXPECT_EQ(escaped.find_first_of("$#*"), std::string::npos);
  std::string back;
  ASSERT_TRUE(unescape_binary(escaped, back));
  EXPECT_EQ(back, raw);
  EXPECT_FALSE(unescape_binary("abc}", back));  // dangling escape
  // frame() escapes, so a reply with '#' in it cannot end the packet early
  EXPECT_EQ(frame("a#b").substr(0, 5),
            "$a}\x03"
            "b");
}

TEST(GdbPacket, HexHelpers) {
  const uint8_t bytes[] = {0x00, 0x7f, 0xff};
  EXPECT_EQ(to_hex(bytes, 3), "007fff");
  EXPECT_EQ(to_hex("reset"), "7265736574");
  std::vector<uint8_t> out;
  ASSERT_TRUE(from_hex("007FfF", out));
  EXPECT_EQ(out, (std::vector<uint8_t>{0x00, 0x7f, 0xff}));
  EXPECT_FALSE(from_hex("abc", out));  // odd length
  EXPECT_FALSE(from_hex("zz", out));
  uint64_t v = 0;
  ASSERT_TRUE(parse_hex("8000a1c", v));
  EXPECT_EQ(v, 0x8000a1cu);
  EXPECT_FALSE(parse_hex("", v));
  EXPECT_FALSE(parse_hex("12g", v));
  EXPECT_FALSE(parse_hex("11112222333344445", v));  // does not fit 64 bits
}

}  // namespace
}  // namespace sf::emu::gdb
