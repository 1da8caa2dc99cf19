// What the host's benchmark programs share: a percentile of timings and the JSON line
// tools/bench.py collects ({"name", "value", "unit"} on stdout).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <vector>

namespace sf::host::perf {

// The p-quantile (0..1) of the samples, nearest rank below.
inline double percentile(std::vector<double> samples, double p) {
  std::sort(samples.begin(), samples.end());
  return samples[static_cast<size_t>(p * static_cast<double>(samples.size() - 1))];
}

inline void emit(const char *name, double value, const char *unit) {
  std::printf("{\"name\": \"%s\", \"value\": %.3f, \"unit\": \"%s\"}\n", name, value, unit);
}

}  // namespace sf::host::perf
