// Writes frames in the candump log format (`candump -L`), readable by can-utils' canplayer,
// python-can's LogReader and cantools: "(sec.usec) iface ID##<flags><data>" for FD frames.
// Timestamps are the bench's virtual time, so equal runs give byte-identical logs.
#pragma once

#include <cstdio>
#include <string>

#include "sf/bus/frame.hpp"

namespace sf::bus {

std::string candump_line(const Frame& frame, const std::string& iface);

class CandumpWriter {
 public:
  CandumpWriter(const std::string& path, std::string iface);
  ~CandumpWriter();
  CandumpWriter(const CandumpWriter&) = delete;
  CandumpWriter& operator=(const CandumpWriter&) = delete;
  void write(const Frame& frame);

 private:
  std::FILE* file_ = nullptr;
  std::string iface_;
};

}  // namespace sf::bus
