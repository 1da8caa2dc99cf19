// Seeded standard normal draws (Box-Muller over splitmix64): the same sequence on every
// platform for a seed, so a bench run is reproducible bit for bit.
#pragma once

#include <cmath>
#include <cstdint>

namespace sf::bench {

class SeededGaussian {
 public:
  explicit SeededGaussian(uint64_t seed) : state_(seed * 0xD1342543DE82EF95ull + 1) {}

  double operator()() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

 private:
  double uniform() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;
  }

  uint64_t state_;
};

}  // namespace sf::bench
