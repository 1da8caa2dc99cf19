// The one candump writer and reader (`candump -L` log format), readable by can-utils'
// canplayer, python-can's LogReader and cantools: "(sec.usec) iface ID##<flags><data>" for
// FD frames (flags nibble: 1 BRS, 2 ESI), "(sec.usec) iface ID#<data>" for classic ones.
// Timestamps are the bench's virtual time, so equal runs give byte-identical logs. Used by the
// bench (both buses) and the emulator runner (sf_emu_run).
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "sf/bus/frame.hpp"

namespace sf::bus {

// One log line (with its newline). fd: an FD frame ("##"); a classic frame otherwise ("#").
std::string candump_line(const Frame &frame, const std::string &iface, bool fd = true);
// Parses "(t) iface ID#..." or, without the time and interface, "ID#..." (t_ns then 0); an FD
// line sets kFlagFdf. Returns nothing and sets `error`, naming what is wrong, on bad input.
std::optional<Frame> parse_candump(const std::string &line, std::string &error);

class CandumpWriter {
 public:
  CandumpWriter(const std::string &path, std::string iface);
  ~CandumpWriter();
  CandumpWriter(const CandumpWriter &) = delete;
  CandumpWriter &operator=(const CandumpWriter &) = delete;
  void write(const Frame &frame);

 private:
  std::FILE *file_ = nullptr;
  std::string iface_;
};

}  // namespace sf::bus
