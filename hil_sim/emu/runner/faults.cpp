#include "faults.hpp"

#include <cstdlib>
#include <stdexcept>

namespace sf::emu::runner {

sf::bench::FootFault parse_fault(const std::string &text) {
  sf::bench::FootFault f;
  std::string s = text;
  const size_t at = s.find('@');
  if (at != std::string::npos) {
    char *end = nullptr;
    const double t_s = std::strtod(s.substr(0, at).c_str(), &end);
    if (*end != '\0' || !(t_s >= 0))
      throw std::invalid_argument("fault '" + text + "': time before '@' must be seconds >= 0");
    f.start_ns = static_cast<uint64_t>(t_s * 1e9 + 0.5);
    s = s.substr(at + 1);
  }
  const size_t colon = s.find(':');
  if (colon != std::string::npos) {
    const int node = node_from_name(s.substr(0, colon));
    if (node == 0) throw std::invalid_argument("fault '" + text + "': node must be " + foot_names_text());
    f.leg = sf::proto::foot_leg(static_cast<uint32_t>(node));
    s = s.substr(colon + 1);
  }
  const size_t eq = s.find('=');
  const std::string name = s.substr(0, eq);
  const std::optional<McuFault> kind = mcu_fault_from_name(name);
  if (!kind) {
    throw std::invalid_argument("fault '" + text + "': unknown fault '" + name + "' (one of " + mcu_fault_names() +
                                ")");
  }
  f.kind = *kind;
  double lo = 0.0, hi = 0.0;
  if (mcu_fault_needs_value(f.kind, &lo, &hi)) {
    if (eq == std::string::npos) throw std::invalid_argument("fault '" + text + "': needs =VALUE");
    char *end = nullptr;
    f.value = std::strtod(s.substr(eq + 1).c_str(), &end);
    if (*end != '\0') throw std::invalid_argument("fault '" + text + "': value is not a number");
    if (f.value < lo || f.value > hi)
      throw std::invalid_argument("fault '" + text + "': value must be in [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]");
  } else if (eq != std::string::npos) {
    throw std::invalid_argument("fault '" + text + "': '" + name + "' takes no value");
  }
  return f;
}

}  // namespace sf::emu::runner
