// The terrain generator: the stones field is what the paper's Fig. 5d shows (large round
// stones close together) for any seed; a block pushes a sole off its face, not into the ground.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "sf/world/terrain.hpp"
#include "sf/world/world.hpp"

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

// A sole (the robot model's LF sole box, alone, free, with its contact options) sitting 4 mm
// into the ground and 20 mm into a block's face at ground level, pressed on by a leg (200 N
// into the face, 300 N down). With the block's bottom face on the ground plane, MuJoCo's
// box-box collision took that face (the least overlap) and pushed the sole down into the
// ground: the two contacts squeezed it with ~0.1-1 MN (as on the blocks walk, 1.6 MN).
TEST(Terrain, ABlockPushesASoleOffItsFaceNotIntoTheGround) {
  TerrainSpec flat;
  const World robot(default_model_path(), flat, StartPose{});
  const mjModel *r = robot.model();
  const int sole_geom = mj_name2id(r, mjOBJ_GEOM, "LF_sole");
  ASSERT_GE(sole_geom, 0);
  const mjtNum *half = r->geom_size + 3 * sole_geom;
  const mjtNum *mu = r->geom_friction + 3 * sole_geom;
  auto num = [](double v) { return std::to_string(v); };
  TerrainSpec spec;
  spec.type = TerrainType::blocks;
  const double face_x = 0.5 - spec.block_size_m / 2.0;  // the block's -x face (block at x 0.5)
  const std::string xml =
      "<mujoco><option timestep=\"" + num(r->opt.timestep) + "\" cone=\"" +
      (r->opt.cone == mjCONE_PYRAMIDAL ? "pyramidal" : "elliptic") + "\" impratio=\"" + num(r->opt.impratio) +
      "\"/><default><default class=\"terrain\"><geom contype=\"0\" conaffinity=\"1\" condim=\"3\"/>"
      "</default></default><worldbody>" +
      terrain_mjcf(spec, {0.5, 0.0, 5.0, 5.0}) + "<body name=\"sole\" pos=\"" + num(face_x - half[0] + 0.02) + " 0 " +
      num(half[2] - 0.004) + "\"><freejoint/><geom type=\"box\" size=\"" + num(half[0]) + ' ' + num(half[1]) + ' ' +
      num(half[2]) + "\" mass=\"" + num(r->body_mass[r->geom_bodyid[sole_geom]]) +
      "\" contype=\"1\" conaffinity=\"0\" condim=\"3\" friction=\"" + num(mu[0]) + ' ' + num(mu[1]) + ' ' + num(mu[2]) +
      "\"/></body></worldbody></mujoco>";
  const std::string path = testing::TempDir() + "sole_at_block.xml";
  std::ofstream(path) << xml;
  char error[512] = "";
  mjModel *m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  mjData *d = mj_makeData(m);
  const int sole = mj_name2id(m, mjOBJ_BODY, "sole");
  double max_normal_sum_n = 0.0, min_z_m = 1.0;
  for (int step = 0; step < 200; ++step) {
    d->xfrc_applied[6 * sole + 0] = 200.0;
    d->xfrc_applied[6 * sole + 2] = -300.0;
    mj_step(m, d);
    double normal_sum_n = 0.0;
    for (int c = 0; c < d->ncon; ++c) {
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      normal_sum_n += f[0];
    }
    max_normal_sum_n = std::max(max_normal_sum_n, normal_sum_n);
    min_z_m = std::min(min_z_m, d->xpos[3 * sole + 2]);
  }
  // The contacts push the sole out of the face and carry the leg's push, no squeeze: measured
  // 2.7 kN at most (the 20 mm overlap resolved), 805 kN with the block's bottom face on the
  // ground plane. The sole is not driven into the ground (its centre starts 3.5 mm above it).
  EXPECT_LT(max_normal_sum_n, 5000.0) << "at its lowest the sole was at z " << min_z_m << " m";
  EXPECT_GT(min_z_m, 0.0);
  mj_deleteData(d);
  mj_deleteModel(m);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace sf::world
