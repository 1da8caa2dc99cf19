// libFuzzer target: the bench's scenario parser on any text. The contract of a bad scenario
// is one ScenarioError naming the file and the key; any other exception escaping (a yaml-cpp
// conversion error, ...) or a sanitizer finding is a bug. An accepted scenario holds values
// inside the documented ranges (spot checks).
#include <string>

#include "fuzz_check.h"
#include "scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const std::string text(reinterpret_cast<const char *>(data), size);
  try {
    const sf::bench::Scenario s = sf::bench::parse_scenario(text, "fuzz.yaml");
    SF_FUZZ_REQUIRE(s.duration_s >= 0.0025 && s.duration_s <= 3600.0, "duration %g", s.duration_s);
    SF_FUZZ_REQUIRE(s.terrain.friction >= 0.05 && s.terrain.friction <= 2.0, "friction %g", s.terrain.friction);
  } catch (const sf::bench::ScenarioError &e) {
    SF_FUZZ_REQUIRE(std::string(e.what()).rfind("scenario fuzz.yaml", 0) == 0, "error does not name the file: %s",
                    e.what());
  }
  return 0;
}
