// candump log lines (can-utils `candump -l` format): "(seconds.micros) iface ID#DATA" for
// classic frames and "(seconds.micros) iface ID##F DATA" for CAN FD, F = flags nibble
// (1 BRS, 2 ESI). Also parses such lines (frames the runner sends to the feet).
#pragma once

#include <optional>
#include <string>

#include "sf/emu/foot_mcu.hpp"

namespace sf::emu::runner {

std::string candump_line(const CanFdFrame& frame, const std::string& iface = "can0");
// Parses "(t) iface ID#..." or, without the time and interface, "ID#..." (t from the caller).
// Returns nothing and sets `error` on malformed input.
std::optional<CanFdFrame> parse_candump(const std::string& line, std::string& error);

}  // namespace sf::emu::runner
