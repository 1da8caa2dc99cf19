// The per-foot config pages (firmware/BOARD.md: an A/B pair) as the emulator reads them from
// the target's flash image: node ID and the physical calibration of the bridges, which the
// ADC model inverts. The page chosen is the one the firmware boots from (the newer valid one);
// with neither valid, the firmware's built-in defaults (valid = false).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sf::emu {

constexpr uint32_t kConfigPageOffset = 0x7F800;   // page A, 0x0807_F800 in flash
constexpr uint32_t kConfigPageBOffset = 0x7F000;  // page B, 0x0807_F000
constexpr uint32_t kConfigMagic = 0x46435346u;    // "FSCF"
constexpr uint16_t kConfigVersion = 1;
constexpr uint16_t kConfigPayloadBytes = 180;

struct FootConfig {
  bool valid = false;
  std::string problem;  // why the page is not valid (both pages' reasons)
  bool from_page_b = false;
  uint8_t node_id = 1;
  std::array<double, 36> calibration{};  // C, row-major: w = C (x - x0)
  std::array<double, 6> bridge_offset{};
  double contact_on_n = 40.0, contact_off_n = 20.0;
};

// Built-in defaults (firmware/src/config.c): node 1 (LF), C = diag(800, 800, 2000, 20, 20, 20).
FootConfig default_foot_config();
FootConfig parse_config_page(const std::vector<uint8_t> &flash);

}  // namespace sf::emu
