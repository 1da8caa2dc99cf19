#include "config_page.hpp"

#include <cmath>
#include <cstring>

#include "crc.hpp"

namespace sf::emu {

namespace {
template <typename T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // little-endian host, as the MCU
  return v;
}
}  // namespace

FootConfig default_foot_config() {
  FootConfig cfg;
  const double diag[6] = {800.0, 800.0, 2000.0, 20.0, 20.0, 20.0};
  for (int i = 0; i < 6; ++i) cfg.calibration[i * 6 + i] = diag[i];
  return cfg;
}

FootConfig parse_config_page(const std::vector<uint8_t>& flash) {
  FootConfig cfg = default_foot_config();
  auto fail = [&cfg](const char* why) {
    cfg.problem = why;
    return cfg;
  };
  if (flash.size() < kConfigPageOffset + 2048) return fail("flash image too small");
  const uint8_t* page = flash.data() + kConfigPageOffset;
  if (load<uint32_t>(page) == 0xFFFFFFFFu) return fail("config page erased");
  if (load<uint32_t>(page) != kConfigMagic) return fail("config page: wrong magic");
  if (load<uint16_t>(page + 4) != kConfigVersion) return fail("config page: unknown layout version");
  if (load<uint16_t>(page + 6) != kConfigPayloadBytes) return fail("config page: wrong payload length");
  const uint32_t crc = load<uint32_t>(page + 8 + kConfigPayloadBytes);
  if (crc != crc32_ieee(page, 8 + kConfigPayloadBytes)) return fail("config page: CRC mismatch");
  const uint8_t* p = page + 8;
  FootConfig parsed;
  parsed.node_id = p[0];
  for (int i = 0; i < 36; ++i) parsed.calibration[i] = load<float>(p + 4 + 4 * i);
  for (int i = 0; i < 6; ++i) parsed.bridge_offset[i] = load<float>(p + 148 + 4 * i);
  parsed.contact_on_n = load<float>(p + 172);
  parsed.contact_off_n = load<float>(p + 176);
  if (parsed.node_id < 1 || parsed.node_id > 4) return fail("config page: node ID not 1..4");
  for (double v : parsed.calibration) {
    if (!std::isfinite(v)) return fail("config page: calibration not finite");
  }
  parsed.valid = true;
  return parsed;
}

}  // namespace sf::emu
