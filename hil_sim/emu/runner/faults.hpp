// Fault injection from the runner's command line: "[T@]NAME[=VALUE]", applied to every foot
// (or to one with "NODE:" in front, NODE = LF, RF, LH, RH) at virtual time T seconds (0 if
// omitted). Names: those of sf/emu/mcu_fault.hpp (sole_who_am_i=ID, sole_stuck, spi1_ber=P,
// adc_crc=P, reset, power_loss, ...); a fault given here stays on for the rest of the run.
// It becomes a foot fault of the bench's (feet.hpp), which switches it on in the lockstep.
#pragma once

#include <string>

#include "feet.hpp"

namespace sf::emu::runner {

// Throws std::invalid_argument naming what is wrong.
sf::bench::FootFault parse_fault(const std::string &text);

}  // namespace sf::emu::runner
