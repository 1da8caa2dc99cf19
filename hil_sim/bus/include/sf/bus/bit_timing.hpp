// Time on the wire of one CAN FD frame (11-bit ID, FD format, optional bit-rate switch).
// Arbitration phase (SOF .. BRS) and the tail (CRC delimiter .. intermission) run at the
// nominal rate, the data phase (ESI .. CRC) at the data rate when BRS is set. Stuff bits:
// the dynamic ones are counted on the frame's real bit sequence (SOF .. data field, a stuff
// bit after 5 equal bits, the stuff bit itself starting a new run); the stuff count field
// and the CRC field carry fixed stuff bits (one per 4 bits, ISO 11898-1:2015). The CRC value
// itself is not computed, so its own contribution is the fixed-stuff count only.
#pragma once

#include <cstdint>

#include "sf/bus/frame.hpp"

namespace sf::bus {

struct BitRates {
  uint32_t nominal_bps = 1'000'000;
  uint32_t data_bps = 5'000'000;
};

struct FrameTiming {
  unsigned nominal_bits = 0;  // incl. their stuff bits
  unsigned data_bits = 0;     // incl. their stuff bits (nominal rate if BRS is off)
  unsigned stuff_bits = 0;    // dynamic + fixed
  uint64_t duration_ns = 0;   // incl. 3 bits intermission
};

FrameTiming frame_timing(const Frame &frame, const BitRates &rates);

}  // namespace sf::bus
