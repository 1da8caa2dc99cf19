// Offscreen pictures of a bench run: MuJoCo 2.2.2's own renderer in an OSMesa context (no
// display), the bench's world (robot + the scenario's terrain) posed from logged states, and
// overlay geometry (arrows, a translucent plane) added to the scene after mjv_updateScene.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scenario.hpp"

namespace sf::render {

struct Camera {
  std::array<double, 3> lookat_m{0.0, 0.0, 0.3};
  double distance_m = 2.2;
  // MuJoCo's free camera: it looks along (cos az cos el, sin az cos el, sin el), so azimuth
  // 90 looks along +y (from the robot's right side) and a negative elevation looks down.
  double azimuth_deg = 120.0;
  double elevation_deg = -20.0;
};

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
};

class SceneRenderer {
 public:
  // Builds the world of `scenario` from the bench's model file and opens a width x height
  // OSMesa context. Throws std::runtime_error with the cause.
  SceneRenderer(const sf::bench::Scenario &scenario, const std::string &model_path, int width, int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer &) = delete;
  SceneRenderer &operator=(const SceneRenderer &) = delete;

  // Pose: base position and orientation (w x y z), then joints by MuJoCo name. Unknown names
  // return false. The variable-pitch plank follows plank_slope().
  void set_base(const std::array<double, 3> &pos_m, const std::array<double, 4> &quat_wxyz);
  bool set_joint(const std::string &name, double angle_rad);
  void set_plank_slope(double slope_deg);
  void set_camera(const Camera &c) { camera_ = c; }

  // Overlays for the next render (cleared by it).
  void add_arrow(const std::array<double, 3> &from_m, const std::array<double, 3> &to_m, double radius_m,
                 const Rgba &c);
  void add_plane(const std::array<double, 3> &centre_m, const std::array<double, 3> &normal, double half_x_m,
                 double half_y_m, const Rgba &c);

  // Renders; rgb gets width*height*3 bytes, rows top-down.
  void render(std::vector<uint8_t> &rgb);
  // World pose of every body (after the last set_*): name, position, quaternion w x y z.
  struct BodyPose {
    std::string name;
    std::array<double, 3> pos_m;
    std::array<double, 4> quat_wxyz;
  };
  std::vector<BodyPose> body_poses();
  // Every geom in its body's frame (world-body geoms: body "world"), with the renderer's colour.
  struct GeomInfo {
    std::string name, body, type;  // type: box sphere capsule cylinder plane ellipsoid mesh
    std::array<double, 3> size, pos_m;
    std::array<double, 4> quat_wxyz;
    std::array<float, 4> rgba;
  };
  std::vector<GeomInfo> geoms() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  void update_kinematics();
  std::unique_ptr<Impl> impl_;
  int width_, height_;
  Camera camera_;
};

}  // namespace sf::render
