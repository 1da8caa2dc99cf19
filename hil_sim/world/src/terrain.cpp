// Terrain geometry. Planks are static bodies rotated about the valley line (the variable
// plank is the same body made mocap), so every plank's top surface passes through the origin.
#include "sf/world/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace sf::world {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPlankThicknessM = 0.04;
// A block's box reaches this far below the ground, out of any foot's reach. MuJoCo's box-box
// collision pushes along the axis of least overlap: with the bottom face on the ground plane, a
// sole pressed into a block's face at ground level overlapped the block least along that bottom
// face, and the block pushed it down into the ground (the two contacts squeezed it with 0.1-1.6
// MN, the F/T reading 0.1-0.5 kN; measured on the blocks walk, issue 12).
constexpr double kBlockBuriedM = 0.05;
constexpr double kDeg = kPi / 180.0;

struct Axis {
  double x, y, z;
};

// Quaternion (w x y z) of a rotation by angle about a unit axis.
void axis_angle_quat(Axis axis, double angle_rad, double q[4]) {
  const double s = std::sin(angle_rad / 2.0);
  q[0] = std::cos(angle_rad / 2.0);
  q[1] = axis.x * s;
  q[2] = axis.y * s;
  q[3] = axis.z * s;
}

std::string friction_attr(double mu) {
  std::ostringstream o;
  o << "friction=\"" << mu << " 0.005 0.0001\"";
  return o.str();
}

// Plank that rises from the valley line (through the origin) toward +x (pitch) / +y (roll)
// when side = +1, or toward -x / -y when side = -1.
void plank_geometry(SlopeDirection dir, int side, double slope_deg, double pos_local[3], double quat[4],
                    double length_m) {
  const double a = slope_deg * kDeg;
  if (dir == SlopeDirection::pitch) {
    // rotating about y by -a lifts +x; the plank extends along local +x (or -x for side -1)
    axis_angle_quat({0, 1, 0}, -side * a, quat);
    pos_local[0] = side * length_m / 2.0;
    pos_local[1] = 0.0;
  } else {
    axis_angle_quat({1, 0, 0}, side * a, quat);
    pos_local[0] = 0.0;
    pos_local[1] = side * length_m / 2.0;
  }
  pos_local[2] = -kPlankThicknessM / 2.0;
}

void emit_plank(std::ostringstream &o, const TerrainSpec &s, const char *name, int side, double slope_deg, bool mocap) {
  double pos[3], quat[4];
  plank_geometry(s.direction, side, slope_deg, pos, quat, s.plank_length_m);
  o << "<body name=\"" << name << "\" pos=\"0 0 0\" quat=\"" << quat[0] << ' ' << quat[1] << ' ' << quat[2] << ' '
    << quat[3] << "\"" << (mocap ? " mocap=\"true\"" : "") << ">\n"
    << "  <geom name=\"" << name << "_geom\" class=\"terrain\" group=\"" << kTerrainGeomGroup
    << "\" type=\"box\" pos=\"" << pos[0] << ' ' << pos[1] << ' ' << pos[2] << "\" size=\"" << s.plank_length_m / 2.0
    << ' ' << s.plank_length_m / 2.0 << ' ' << kPlankThicknessM / 2.0 << "\" " << friction_attr(s.friction)
    << "/>\n</body>\n";
}

void emit_ground(std::ostringstream &o, const TerrainSpec &s, double z_m) {
  o << "<geom name=\"ground\" class=\"terrain\" group=\"" << kTerrainGeomGroup << "\" type=\"plane\" pos=\"0 0 " << z_m
    << "\" size=\"0 0 0.05\" " << friction_attr(s.friction) << "/>\n";
}

void emit_tube(std::ostringstream &o, const TerrainSpec &s) {
  const double r = s.tube_diameter_m / 2.0;
  const double wall = 0.06;
  const double rc = r + wall / 2.0;
  const int n = s.tube_staves;
  // 4 % wider than the chord so neighbouring staves overlap and leave no gap
  const double half_width = 1.04 * r * std::tan(kPi / n);
  for (int k = 0; k < n; ++k) {
    const double theta = 2.0 * kPi * k / n;                  // 0 = bottom of the tube
    if (std::cos(theta) < std::cos(135.0 * kDeg)) continue;  // the top stays open (lighter)
    double q[4];
    axis_angle_quat({1, 0, 0}, theta, q);
    o << "<geom name=\"tube_stave" << k << "\" class=\"terrain\" group=\"" << kTerrainGeomGroup
      << "\" type=\"box\" pos=\"0 " << rc * std::sin(theta) << ' ' << r - rc * std::cos(theta) << "\" quat=\"" << q[0]
      << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << "\" size=\"" << s.tube_length_m / 2.0 << ' ' << half_width << ' '
      << wall / 2.0 << "\" " << friction_attr(s.friction) << "/>\n";
  }
  emit_ground(o, s, -0.2);  // outside the tube, below its wall
}

// Paper Fig. 5d: large round stones close together. The stones sit on a triangular lattice
// (pitch stone_spacing_m, rows offset by half a pitch) whose origin, each stone's jitter
// (up to 15 % of the pitch) and radius are drawn from the seed. Buried by half their radius,
// a stone's cap meets the ground in a circle of 0.87 r; with the default spacing (0.30 m for
// r in [0.15, 0.25] m) neighbouring caps overlap and the lattice's holes are covered by
// stones of the mean radius, so a foot lands on a stone almost anywhere in the field (the
// share is measured per run: tools/sf_analysis/stones.py). A different seed moves the
// lattice under the robot, not the density.
void emit_stones(std::ostringstream &o, const TerrainSpec &s) {
  emit_ground(o, s, 0.0);
  std::mt19937_64 rng(s.seed);  // mt19937_64's sequence is fixed by the standard
  auto uniform = [&rng](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const double pitch = s.stone_spacing_m;
  const double row = pitch * std::sqrt(3.0) / 2.0;
  const double half = s.stone_area_m / 2.0;
  const double origin_x = uniform(0.0, pitch), origin_y = uniform(0.0, row);
  const int rows = static_cast<int>(std::ceil(s.stone_area_m / row)) + 2;
  const int cols = static_cast<int>(std::ceil(s.stone_area_m / pitch)) + 2;
  int k = 0;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const double jitter_x = uniform(-0.15, 0.15) * pitch;
      const double jitter_y = uniform(-0.15, 0.15) * pitch;
      const double radius = uniform(s.stone_radius_min_m, s.stone_radius_max_m);
      const double x = -half - pitch + origin_x + (j % 2) * pitch / 2.0 + i * pitch + jitter_x;
      const double y = -half - row + origin_y + j * row + jitter_y;
      if (std::fabs(x) > half || std::fabs(y) > half) continue;  // the field is a square
      o << "<geom name=\"stone" << k++ << "\" class=\"terrain\" group=\"" << kTerrainGeomGroup
        << "\" type=\"sphere\" pos=\"" << x << ' ' << y << ' ' << -0.5 * radius << "\" size=\"" << radius << "\" "
        << friction_attr(s.friction) << "/>\n";
    }
  }
}

}  // namespace

const char *terrain_name(TerrainType type) {
  switch (type) {
    case TerrainType::flat: return "flat";
    case TerrainType::blocks: return "blocks";
    case TerrainType::v_planks: return "v_planks";
    case TerrainType::variable_pitch: return "variable_pitch";
    case TerrainType::sewer_tube: return "sewer_tube";
    case TerrainType::stones: return "stones";
  }
  return "?";
}

bool parse_terrain_type(const std::string &name, TerrainType &out) {
  for (TerrainType t : {TerrainType::flat, TerrainType::blocks, TerrainType::v_planks, TerrainType::variable_pitch,
                        TerrainType::sewer_tube, TerrainType::stones}) {
    if (name == terrain_name(t)) {
      out = t;
      return true;
    }
  }
  return false;
}

std::string terrain_mjcf(const TerrainSpec &s, const std::array<double, 4> &block_feet_xy) {
  std::ostringstream o;
  o.precision(9);
  switch (s.type) {
    case TerrainType::flat: emit_ground(o, s, 0.0); break;
    case TerrainType::blocks:
      emit_ground(o, s, 0.0);
      for (int k = 0; k < 2; ++k) {
        o << "<geom name=\"block" << k << "\" class=\"terrain\" group=\"" << kTerrainGeomGroup
          << "\" type=\"box\" pos=\"" << block_feet_xy[2 * k] << ' ' << block_feet_xy[2 * k + 1] << ' '
          << (s.block_height_m - kBlockBuriedM) / 2.0 << "\" size=\"" << s.block_size_m / 2.0 << ' '
          << s.block_size_m / 2.0 << ' ' << (s.block_height_m + kBlockBuriedM) / 2.0 << "\" "
          << friction_attr(s.friction) << "/>\n";
      }
      break;
    case TerrainType::v_planks:
      emit_plank(o, s, "terrain_plank_a", +1, s.slope_a_deg, false);
      emit_plank(o, s, "terrain_plank_b", -1, s.slope_b_deg, false);
      emit_ground(o, s, -0.3);
      break;
    case TerrainType::variable_pitch:
      emit_plank(o, s, kVariablePlankBody, +1, s.slope_a_deg, true);
      emit_plank(o, s, "terrain_plank_b", -1, s.slope_b_deg, false);
      emit_ground(o, s, -0.3);
      break;
    case TerrainType::sewer_tube: emit_tube(o, s); break;
    case TerrainType::stones: emit_stones(o, s); break;
  }
  return o.str();
}

double variable_slope_deg(const TerrainSpec &s, double t_s) {
  return std::min(s.ramp_max_deg, s.slope_a_deg + s.ramp_rate_degps * std::max(0.0, t_s));
}

void variable_plank_pose(const TerrainSpec &s, double slope_deg, double pos[3], double quat[4]) {
  double local[3];
  plank_geometry(s.direction, +1, slope_deg, local, quat, s.plank_length_m);
  pos[0] = pos[1] = pos[2] = 0.0;  // the body sits on the valley line; its geom is offset
}

}  // namespace sf::world
