// The terrain generator: the stones field is what the paper's Fig. 5d shows (large round
// stones close together) for any seed.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "sf/world/terrain.hpp"

namespace sf::world {
namespace {

struct Stone {
  double x, y, z, r;
};

std::vector<Stone> stones_of(const std::string &mjcf) {
  static const std::regex kStone(R"re(type="sphere" pos="([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)" size="([0-9.e]+)")re");
  std::vector<Stone> out;
  for (auto it = std::sregex_iterator(mjcf.begin(), mjcf.end(), kStone); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])});
  return out;
}

TerrainSpec stones_spec(uint64_t seed) {
  TerrainSpec s;
  s.type = TerrainType::stones;
  s.seed = seed;
  return s;
}

// Share of a grid of ground points (2 cm) inside the field (10 cm from its edge) that lie under a
// stone's cap (where the sphere rises above the ground plane z = 0).
double covered_share(const std::vector<Stone> &stones, double half_m) {
  int covered = 0, total = 0;
  for (double x = -half_m; x <= half_m; x += 0.02) {
    for (double y = -half_m; y <= half_m; y += 0.02) {
      ++total;
      for (const Stone &s : stones) {
        const double d2 = (x - s.x) * (x - s.x) + (y - s.y) * (y - s.y);
        if (d2 < s.r * s.r - s.z * s.z) {
          ++covered;
          break;
        }
      }
    }
  }
  return static_cast<double>(covered) / total;
}

TEST(Terrain, StonesCoverTheFieldForEverySeed) {
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const auto stones = stones_of(terrain_mjcf(stones_spec(seed), {}));
    ASSERT_GT(stones.size(), 40u) << seed;  // 2 m x 2 m at 0.30 m pitch
    for (const Stone &s : stones) {
      EXPECT_GE(s.r, 0.15);
      EXPECT_LE(s.r, 0.25);
      EXPECT_NEAR(s.z, -0.5 * s.r, 1e-8);  // half buried (9 digits in the MJCF)
      EXPECT_LE(std::fabs(s.x), 1.0);
      EXPECT_LE(std::fabs(s.y), 1.0);
    }
    EXPECT_GT(covered_share(stones, 0.9), 0.9) << "seed " << seed;  // measured 0.925 at worst
  }
}

TEST(Terrain, StonesArePlacedFromTheSeed) {
  EXPECT_EQ(terrain_mjcf(stones_spec(3), {}), terrain_mjcf(stones_spec(3), {}));
  EXPECT_NE(terrain_mjcf(stones_spec(3), {}), terrain_mjcf(stones_spec(4), {}));
}

}  // namespace
}  // namespace sf::world
