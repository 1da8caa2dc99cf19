#include "sf/emu/mcu_fault.hpp"

// Names and values only (no emulator): the scenario parser links this alone.

#include <array>
#include <cstdint>
#include <utility>

namespace sf::emu {
namespace {

constexpr std::array<std::pair<McuFault, const char *>, 13> kNames{{
    {McuFault::reset, "reset"},
    {McuFault::power_loss, "power_loss"},
    {McuFault::sole_who_am_i, "sole_who_am_i"},
    {McuFault::shank_who_am_i, "shank_who_am_i"},
    {McuFault::sole_stuck, "sole_stuck"},
    {McuFault::shank_stuck, "shank_stuck"},
    {McuFault::sole_saturated, "sole_saturated"},
    {McuFault::shank_saturated, "shank_saturated"},
    {McuFault::adc_stuck, "adc_stuck"},
    {McuFault::adc_saturated, "adc_saturated"},
    {McuFault::spi1_ber, "spi1_ber"},
    {McuFault::spi2_ber, "spi2_ber"},
    {McuFault::adc_crc, "adc_crc"},
}};

}  // namespace

std::optional<McuFault> mcu_fault_from_name(const std::string &name) {
  for (const auto &[f, n] : kNames)
    if (name == n) return f;
  return std::nullopt;
}

const char *mcu_fault_name(McuFault f) {
  for (const auto &[k, n] : kNames)
    if (k == f) return n;
  return "?";
}

std::string mcu_fault_names() {
  std::string out;
  for (const auto &[f, n] : kNames) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

bool mcu_fault_needs_value(McuFault f, double *lo, double *hi) {
  double l = 0.0, h = 1.0;
  bool needs = true;
  switch (f) {
    case McuFault::sole_who_am_i:
    case McuFault::shank_who_am_i: h = 255.0; break;
    case McuFault::spi1_ber:
    case McuFault::spi2_ber:
    case McuFault::adc_crc: break;
    default: needs = false;
  }
  if (lo) *lo = l;
  if (hi) *hi = h;
  return needs;
}

bool mcu_fault_is_instant(McuFault f) { return f == McuFault::reset; }

}  // namespace sf::emu
