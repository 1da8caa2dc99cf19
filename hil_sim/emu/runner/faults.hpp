// Fault injection from the runner's command line: "[T@]NAME[=VALUE]", applied to every foot
// (or to one with "NODE:" in front, NODE = LF, RF, LH, RH) at virtual time T seconds (0 if
// omitted). Names: sole_who_am_i=ID, shank_who_am_i=ID, sole_stuck, shank_stuck,
// sole_saturated, shank_saturated, adc_stuck, adc_saturated, spi1_ber=P, spi2_ber=P,
// adc_crc=P, reset.
#pragma once

#include <string>
#include <vector>

#include "sf/emu/foot_mcu.hpp"

namespace sf::emu::runner {

struct Fault {
  double t_s = 0.0;
  int node = 0;  // 0: every foot
  std::string name;
  double value = 0.0;
};

// Throws std::invalid_argument naming what is wrong.
Fault parse_fault(const std::string& text);
void apply_fault(FootMcu& foot, const Fault& fault);

}  // namespace sf::emu::runner
