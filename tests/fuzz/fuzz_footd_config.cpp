// libFuzzer target: footd's configuration parser on any text. The contract of a bad file is
// one FootdConfigError naming the file; any other exception escaping (a yaml-cpp conversion
// error, std::out_of_range, ...) or a sanitizer finding is a bug. A file it accepts must
// hold values inside the documented ranges (spot checks of the derived ones).
#include <string>

#include "fuzz_check.h"
#include "sf/host/footd_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string text(reinterpret_cast<const char *>(data), size);
  try {
    const sf::host::FootdConfig c = sf::host::parse_footd_config(text, "/fuzz/footd.yaml");
    SF_FUZZ_REQUIRE(c.feet.stale_after_us >= 2500 && c.feet.stale_after_us <= 1000000, "stale_after_us %llu",
                    static_cast<unsigned long long>(c.feet.stale_after_us));
    SF_FUZZ_REQUIRE(c.wbc.gamma >= 0.0 && c.wbc.gamma <= 1.0, "gamma %g", c.wbc.gamma);
    SF_FUZZ_REQUIRE(c.standing.settle_max_s >= c.standing.settle_min_s, "settle window");
  } catch (const sf::host::FootdConfigError &e) {
    SF_FUZZ_REQUIRE(std::string(e.what()).rfind("/fuzz/footd.yaml", 0) == 0,
                    "error does not start with the file name: %s", e.what());
  }
  return 0;
}
