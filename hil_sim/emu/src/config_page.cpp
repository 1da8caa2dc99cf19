#include "config_page.hpp"

#include <cmath>
#include <cstring>

#include "crc.hpp"

namespace sf::emu {

namespace {
template <typename T>
T load(const uint8_t *p) {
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

namespace {
// One page of the A/B pair; sequence is set for a valid page.
FootConfig parse_page(const uint8_t *page, uint16_t &sequence) {
  FootConfig cfg = default_foot_config();
  auto fail = [&cfg](const char *why) {
    cfg.problem = why;
    return cfg;
  };
  if (load<uint32_t>(page) == 0xFFFFFFFFu) return fail("erased");
  if (load<uint32_t>(page) != kConfigMagic) return fail("wrong magic");
  if (load<uint16_t>(page + 4) != kConfigVersion) return fail("unknown layout version");
  if (load<uint16_t>(page + 6) != kConfigPayloadBytes) return fail("wrong payload length");
  const uint32_t crc = load<uint32_t>(page + 8 + kConfigPayloadBytes);
  if (crc != crc32_ieee(page, 8 + kConfigPayloadBytes)) return fail("CRC mismatch");
  const uint8_t *p = page + 8;
  FootConfig parsed;
  parsed.node_id = p[0];
  for (int i = 0; i < 36; ++i) parsed.calibration[i] = static_cast<double>(load<float>(p + 4 + 4 * i));
  for (int i = 0; i < 6; ++i) parsed.bridge_offset[i] = static_cast<double>(load<float>(p + 148 + 4 * i));
  parsed.contact_on_n = static_cast<double>(load<float>(p + 172));
  parsed.contact_off_n = static_cast<double>(load<float>(p + 176));
  if (parsed.node_id < 1 || parsed.node_id > 4) return fail("node ID not 1..4");
  for (double v : parsed.calibration) {
    if (!std::isfinite(v)) return fail("calibration not finite");
  }
  for (double v : parsed.bridge_offset) {
    if (!std::isfinite(v) || std::fabs(v) > 1.0) return fail("bridge offset not within +-1");
  }
  if (!std::isfinite(parsed.contact_on_n) || !std::isfinite(parsed.contact_off_n) || parsed.contact_off_n < 0.0 ||
      parsed.contact_off_n >= parsed.contact_on_n) {
    return fail("contact thresholds not 0 <= off < on");
  }
  sequence = load<uint16_t>(p + 2);
  parsed.valid = true;
  return parsed;
}
}  // namespace

FootConfig parse_config_page(const std::vector<uint8_t> &flash) {
  if (flash.size() < kConfigPageOffset + 2048) {
    FootConfig cfg = default_foot_config();
    cfg.problem = "flash image too small";
    return cfg;
  }
  uint16_t seq_a = 0, seq_b = 0;
  FootConfig a = parse_page(flash.data() + kConfigPageOffset, seq_a);
  FootConfig b = parse_page(flash.data() + kConfigPageBOffset, seq_b);
  // As the firmware (firmware/src/config.c): the newer valid page, B when it is ahead of A
  // by 1..32767 (mod 2^16), A on a tie.
  const bool b_newer = static_cast<int16_t>(static_cast<uint16_t>(seq_b - seq_a)) > 0;
  if (b.valid && (!a.valid || b_newer)) {
    b.from_page_b = true;
    return b;
  }
  if (a.valid) return a;
  a.problem = "config page A: " + a.problem + "; config page B: " + b.problem;
  return a;
}

}  // namespace sf::emu
