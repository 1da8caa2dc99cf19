// Virtual time of one emulated MCU, counted in core cycles at 170 MHz.
// Cycles per instruction from cycle_model.hpp, charged per executed basic block (foot_mcu.hpp).
#pragma once

#include <cstdint>

namespace sf::emu {

constexpr uint64_t kCoreHz = 170'000'000;

// ns = cycles * 100 / 17 exactly (170 MHz = 17 cycles per 100 ns); floor.
constexpr uint64_t cycles_to_ns(uint64_t cycles) { return cycles / 17 * 100 + cycles % 17 * 100 / 17; }
// Smallest cycle count whose time is >= t_ns.
constexpr uint64_t ns_to_cycles(uint64_t t_ns) { return t_ns / 100 * 17 + (t_ns % 100 * 17 + 99) / 100; }
constexpr uint64_t seconds_to_cycles(double s) { return static_cast<uint64_t>(s * kCoreHz + 0.5); }

struct VirtualClock {
  uint64_t cycles = 0;  // now, at the end of the basic block being executed
  uint64_t ns() const { return cycles_to_ns(cycles); }
};

}  // namespace sf::emu
