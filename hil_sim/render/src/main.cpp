// sf_render: the bench world drawn by MuJoCo's renderer in an OSMesa context, driven line by
// line on stdin. It is the drawing engine behind tools/render_run (which replays a run folder
// and encodes stills and videos) and the pose source of tools/export_mcap. See --help.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "scene_renderer.hpp"
#include "sf/world/world.hpp"

namespace {

constexpr const char *kProtocol = R"(
Commands on stdin, one per line (units: m, rad, deg for the camera and the slope):
  base X Y Z QW QX QY QZ            base pose in the world
  joint NAME ANGLE                   a hinge by its MuJoCo name (LF_HAA, ..., LF_ANKLE_PITCH)
  slope DEG                          slope of the variable-pitch plank
  camera LX LY LZ DIST AZ EL         free camera: look-at point, distance, azimuth, elevation
  arrow X0 Y0 Z0 X1 Y1 Z1 RADIUS R G B A       overlay arrow (colour 0..1) for the next render
  plane CX CY CZ NX NY NZ HX HY R G B A        overlay rectangle (half sizes HX, HY) with normal N
  render                             writes WIDTH*HEIGHT*3 bytes of RGB, rows top-down
  poses                              writes "NAME X Y Z QW QX QY QZ" per body, then "end"
  geoms                              writes "NAME BODY TYPE SX SY SZ X Y Z QW QX QY QZ R G B A"
                                     per geom (in its body's frame), then "end"
On start it writes "ready WIDTH HEIGHT"; an unknown or malformed command is an error (exit 2).
)";

bool fail(int line_no, const std::string &line, const std::string &why) {
  std::fprintf(stderr, "sf_render: stdin line %d '%s': %s\n", line_no, line.c_str(), why.c_str());
  return false;
}

template <size_t N>
bool read_numbers(std::istringstream &in, std::array<double, N> &v) {
  for (double &x : v) {
    if (!(in >> x)) return false;
  }
  std::string rest;
  return !(in >> rest);
}

bool run(sf::render::SceneRenderer &r) {
  std::string line;
  int line_no = 0;
  std::vector<uint8_t> rgb;
  while (std::getline(std::cin, line)) {
    ++line_no;
    std::istringstream in(line);
    std::string cmd;
    if (!(in >> cmd)) continue;
    if (cmd == "base") {
      std::array<double, 7> v{};
      if (!read_numbers(in, v)) return fail(line_no, line, "expects 7 numbers");
      r.set_base({v[0], v[1], v[2]}, {v[3], v[4], v[5], v[6]});
    } else if (cmd == "joint") {
      std::string name;
      std::array<double, 1> a{};
      if (!(in >> name) || !read_numbers(in, a)) return fail(line_no, line, "expects NAME ANGLE");
      if (!r.set_joint(name, a[0])) return fail(line_no, line, "the model has no hinge named " + name);
    } else if (cmd == "slope") {
      std::array<double, 1> a{};
      if (!read_numbers(in, a)) return fail(line_no, line, "expects 1 number");
      r.set_plank_slope(a[0]);
    } else if (cmd == "camera") {
      std::array<double, 6> v{};
      if (!read_numbers(in, v)) return fail(line_no, line, "expects 6 numbers");
      r.set_camera({{v[0], v[1], v[2]}, v[3], v[4], v[5]});
    } else if (cmd == "arrow") {
      std::array<double, 11> v{};
      if (!read_numbers(in, v)) return fail(line_no, line, "expects 11 numbers");
      r.add_arrow(
          {v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6],
          {static_cast<float>(v[7]), static_cast<float>(v[8]), static_cast<float>(v[9]), static_cast<float>(v[10])});
    } else if (cmd == "plane") {
      std::array<double, 12> v{};
      if (!read_numbers(in, v)) return fail(line_no, line, "expects 12 numbers");
      r.add_plane(
          {v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6], v[7],
          {static_cast<float>(v[8]), static_cast<float>(v[9]), static_cast<float>(v[10]), static_cast<float>(v[11])});
    } else if (cmd == "render") {
      r.render(rgb);
      std::fwrite(rgb.data(), 1, rgb.size(), stdout);
      std::fflush(stdout);
    } else if (cmd == "poses") {
      for (const auto &p : r.body_poses()) {
        std::fprintf(stdout, "%s %.6f %.6f %.6f %.7f %.7f %.7f %.7f\n", p.name.c_str(), p.pos_m[0], p.pos_m[1],
                     p.pos_m[2], p.quat_wxyz[0], p.quat_wxyz[1], p.quat_wxyz[2], p.quat_wxyz[3]);
      }
      std::fputs("end\n", stdout);
      std::fflush(stdout);
    } else if (cmd == "geoms") {
      for (const auto &g : r.geoms()) {
        std::fprintf(stdout, "%s %s %s %.6f %.6f %.6f %.6f %.6f %.6f %.7f %.7f %.7f %.7f %.3f %.3f %.3f %.3f\n",
                     g.name.c_str(), g.body.c_str(), g.type.c_str(), g.size[0], g.size[1], g.size[2], g.pos_m[0],
                     g.pos_m[1], g.pos_m[2], g.quat_wxyz[0], g.quat_wxyz[1], g.quat_wxyz[2], g.quat_wxyz[3],
                     static_cast<double>(g.rgba[0]), static_cast<double>(g.rgba[1]), static_cast<double>(g.rgba[2]),
                     static_cast<double>(g.rgba[3]));
      }
      std::fputs("end\n", stdout);
      std::fflush(stdout);
    } else {
      return fail(line_no, line, "unknown command");
    }
  }
  return true;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "sf_render: draws the bench world (robot + the scenario's terrain) offscreen with MuJoCo "
      "2.2.2 and OSMesa, posed and annotated by commands on stdin.\n" +
      std::string(kProtocol)};
  std::string scenario_path, model_path = sf::world::default_model_path();
  int width = 960, height = 540;
  app.add_option("--scenario", scenario_path, "bench scenario YAML (its terrain is drawn)")->required();
  app.add_option("--model", model_path, "robot MJCF built by the build (default: the build tree's)");
  app.add_option("--width", width, "image width in pixels")->check(CLI::Range(16, 4096));
  app.add_option("--height", height, "image height in pixels")->check(CLI::Range(16, 4096));
  CLI11_PARSE(app, argc, argv);
  try {
    const sf::bench::Scenario sc = sf::bench::load_scenario(scenario_path);
    sf::render::SceneRenderer renderer(sc, model_path, width, height);
    std::fprintf(stdout, "ready %d %d\n", width, height);
    std::fflush(stdout);
    return run(renderer) ? 0 : 2;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "sf_render: %s\n", e.what());
    return 2;
  }
}
