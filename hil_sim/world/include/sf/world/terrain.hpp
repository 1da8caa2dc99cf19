// The paper's terrains (Sec. III-A, Fig. 5) as MuJoCo geometry for the bench's world body.
// All terrain geoms use the MJCF class "terrain" (they collide with the robot only) and sit in
// geom group 1, which the world's ray casts use to find the ground under a foot.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sf::world {

enum class TerrainType { flat, blocks, v_planks, variable_pitch, sewer_tube, stones };
enum class SlopeDirection { pitch, roll };  // V valley across the robot's x (pitch) or y (roll)
// blocks: under the left feet (LF, LH: the robot rolls) or the front feet (LF, RF: it pitches).
enum class BlockSide { left, front };

struct TerrainSpec {
  TerrainType type = TerrainType::flat;
  double friction = 0.8;  // sliding friction of terrain and soles alike
  // blocks: 15 cm blocks under two feet (centred on their nominal footholds): the left feet
  // by default (paper Fig. 5a), or the front feet (Fig. 7, blocks in pitch).
  double block_height_m = 0.15;
  BlockSide block_side = BlockSide::left;
  double block_size_m = 0.30;  // square top
  // v_planks / variable_pitch: two planks meeting in a valley line through the origin;
  // slope_a_deg is the plank on the +x (pitch) / +y (roll) side.
  SlopeDirection direction = SlopeDirection::pitch;
  double slope_a_deg = 30.0;
  double slope_b_deg = 19.0;
  double plank_length_m = 1.2;
  // variable_pitch: plank a starts at slope_a_deg and ramps at ramp_rate_degps up to
  // ramp_max_deg (the paper raised one side until the feet slipped, Fig. 8).
  double ramp_rate_degps = 1.0;
  double ramp_max_deg = 45.0;
  // sewer_tube: concave concrete tube along x, built from flat staves around its inside.
  double tube_diameter_m = 1.0;
  double tube_length_m = 3.0;
  int tube_staves = 36;
  // stones (paper Fig. 5d): large round stones close together, half buried, on a jittered
  // triangular lattice of pitch stone_spacing_m placed from the seed (terrain.cpp).
  double stone_spacing_m = 0.30;
  double stone_radius_min_m = 0.15;
  double stone_radius_max_m = 0.25;
  double stone_area_m = 2.0;  // square side around the origin
  uint64_t seed = 1;
};

const char *terrain_name(TerrainType type);
// Parses "flat", "blocks", ...; false if unknown.
bool parse_terrain_type(const std::string &name, TerrainType &out);

// MJCF elements (geoms, and the mocap body of variable_pitch) to put into <worldbody>.
// block_feet_xy: nominal footholds (x, y, x, y) of the two feet on the blocks (for blocks).
std::string terrain_mjcf(const TerrainSpec &spec, const std::array<double, 4> &block_feet_xy);

// variable_pitch: slope of plank a at time t, and the mocap pose of that plank (the plank
// rotates about the valley line).
double variable_slope_deg(const TerrainSpec &spec, double t_s);
void variable_plank_pose(const TerrainSpec &spec, double slope_deg, double pos[3], double quat[4]);

constexpr const char *kVariablePlankBody = "terrain_variable_plank";
constexpr int kTerrainGeomGroup = 1;

}  // namespace sf::world
