#include "scene_renderer.hpp"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>

#include "sf/world/world.hpp"

namespace sf::render {

namespace {

constexpr int kMaxGeoms = 4000;

// Robot in ANYmal's dark grey with black soles, planks in light wood, the ground in grey:
// the overlays' colours (green, red, blue) stay unambiguous against all of them.
void colour_model(mjModel *m) {
  for (int g = 0; g < m->ngeom; ++g) {
    float *rgba = m->geom_rgba + 4 * g;
    const char *name = mj_id2name(m, mjOBJ_GEOM, g);
    const std::string n = name ? name : "";
    const float *c;
    static const float kGround[4] = {0.55f, 0.56f, 0.58f, 1.0f};
    static const float kTerrain[4] = {0.80f, 0.70f, 0.52f, 1.0f};
    static const float kSole[4] = {0.08f, 0.08f, 0.08f, 1.0f};
    static const float kRobot[4] = {0.30f, 0.31f, 0.34f, 1.0f};
    if (n == "ground") {
      c = kGround;
    } else if (m->geom_group[g] == sf::world::kTerrainGeomGroup) {
      c = kTerrain;
    } else if (n.size() >= 5 && n.compare(n.size() - 5, 5, "_sole") == 0) {
      c = kSole;
    } else {
      c = kRobot;
    }
    for (int k = 0; k < 4; ++k) rgba[k] = c[k];
    m->geom_matid[g] = -1;
  }
}

// Rotation matrix (row-major, MuJoCo's) whose z axis is n.
void frame_from_normal(const std::array<double, 3> &n_in, mjtNum mat[9]) {
  mjtNum z[3] = {n_in[0], n_in[1], n_in[2]};
  if (mju_normalize3(z) < 1e-9) z[2] = 1.0;
  mjtNum x[3] = {1.0, 0.0, 0.0};
  if (std::fabs(z[0]) > 0.9) x[0] = 0.0, x[1] = 1.0;
  const mjtNum d = mju_dot3(x, z);
  for (int k = 0; k < 3; ++k) x[k] -= d * z[k];
  mju_normalize3(x);
  mjtNum y[3];
  mju_cross(y, z, x);
  for (int r = 0; r < 3; ++r) {
    mat[3 * r + 0] = x[r];
    mat[3 * r + 1] = y[r];
    mat[3 * r + 2] = z[r];
  }
}

// A sun from above, a little from the front-left, casting shadows (the model has no lights
// of its own; the headlight alone leaves the planks flat and dark).
void add_sun(mjvScene &scn) {
  if (scn.nlight >= mjMAXLIGHT) return;
  mjvLight &l = scn.lights[scn.nlight++];
  l = mjvLight{};
  const float dir[3] = {0.3f, 0.35f, -1.0f};
  const float len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  for (int k = 0; k < 3; ++k) {
    l.dir[k] = dir[k] / len;
    l.pos[k] = -3.0f * l.dir[k];
    l.ambient[k] = 0.1f;
    l.diffuse[k] = 0.6f;
    l.specular[k] = 0.2f;
  }
  l.attenuation[0] = 1.0f;
  l.cutoff = 180.0f;
  l.directional = 1;
  l.castshadow = 1;
}

}  // namespace

struct SceneRenderer::Impl {
  std::unique_ptr<sf::world::World> world;
  mjModel *m = nullptr;
  mjData *d = nullptr;
  int mocap = -1;  // the variable-pitch plank's mocap index, -1 when static
  sf::world::TerrainSpec terrain;
  OSMesaContext gl = nullptr;
  std::vector<uint8_t> gl_buffer;  // OSMesa's window buffer (RGBA); rendering goes offscreen
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  std::vector<mjvGeom> overlays;
  std::vector<float> depth;
};

SceneRenderer::SceneRenderer(const sf::bench::Scenario &scenario, const std::string &model_path, int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 4096 || height > 4096) {
    throw std::runtime_error("image size must be 16..4096 pixels per side");
  }
  Impl &s = *impl_;
  // The bench's own world class builds the model with the scenario's terrain and places the
  // robot as the bench did at t = 0; the renderer poses a copy of that model.
  s.world = std::make_unique<sf::world::World>(model_path, scenario.terrain, scenario.start);
  s.terrain = scenario.terrain;
  s.m = mj_copyModel(nullptr, s.world->model());
  if (s.m == nullptr) throw std::runtime_error("mj_copyModel failed");
  s.m->vis.global.offwidth = width;
  s.m->vis.global.offheight = height;
  s.m->vis.quality.offsamples = 4;
  s.m->vis.headlight.ambient[0] = s.m->vis.headlight.ambient[1] = s.m->vis.headlight.ambient[2] = 0.3f;
  s.m->vis.headlight.diffuse[0] = s.m->vis.headlight.diffuse[1] = s.m->vis.headlight.diffuse[2] = 0.4f;
  s.m->vis.quality.shadowsize = 2048;  // software rendering: the shadow map is much of a frame's cost
  s.m->vis.map.shadowclip = 0.6;       // a tighter shadow frustum: less acne on the robot
  colour_model(s.m);
  s.d = mj_makeData(s.m);
  mju_copy(s.d->qpos, s.world->data()->qpos, s.m->nq);
  if (scenario.terrain.type == sf::world::TerrainType::variable_pitch) {
    const int body = mj_name2id(s.m, mjOBJ_BODY, sf::world::kVariablePlankBody);
    if (body >= 0) s.mocap = s.m->body_mocapid[body];
  }
  set_plank_slope(scenario.terrain.slope_a_deg);

  s.gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (s.gl == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed (is libosmesa6 installed?)");
  s.gl_buffer.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(s.gl, s.gl_buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(s.gl);
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  mjv_defaultScene(&s.scn);
  mjv_defaultCamera(&s.cam);
  mjv_defaultOption(&s.opt);
  for (int g = 0; g < mjNGROUP; ++g) s.opt.sitegroup[g] = 0;  // the tiny IMU / F-T sites
  mjr_defaultContext(&s.con);
  mjv_makeScene(s.m, &s.scn, kMaxGeoms);
  mjr_makeContext(s.m, &s.con, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &s.con);
  if (s.con.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("no offscreen framebuffer");
  s.depth.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  update_kinematics();
}

SceneRenderer::~SceneRenderer() {
  Impl &s = *impl_;
  mjr_freeContext(&s.con);
  mjv_freeScene(&s.scn);
  mj_deleteData(s.d);
  mj_deleteModel(s.m);
  OSMesaDestroyContext(s.gl);
}

void SceneRenderer::set_base(const std::array<double, 3> &pos_m, const std::array<double, 4> &quat_wxyz) {
  Impl &s = *impl_;
  const int adr = s.m->jnt_qposadr[mj_name2id(s.m, mjOBJ_JOINT, "base")];
  for (int k = 0; k < 3; ++k) s.d->qpos[adr + k] = pos_m[static_cast<size_t>(k)];
  for (int k = 0; k < 4; ++k) s.d->qpos[adr + 3 + k] = quat_wxyz[static_cast<size_t>(k)];
  mju_normalize4(s.d->qpos + adr + 3);
}

bool SceneRenderer::set_joint(const std::string &name, double angle_rad) {
  Impl &s = *impl_;
  const int j = mj_name2id(s.m, mjOBJ_JOINT, name.c_str());
  if (j < 0 || s.m->jnt_type[j] != mjJNT_HINGE) return false;
  s.d->qpos[s.m->jnt_qposadr[j]] = angle_rad;
  return true;
}

void SceneRenderer::set_plank_slope(double slope_deg) {
  Impl &s = *impl_;
  if (s.mocap < 0) return;
  sf::world::variable_plank_pose(s.terrain, slope_deg, s.d->mocap_pos + 3 * s.mocap, s.d->mocap_quat + 4 * s.mocap);
}

void SceneRenderer::add_arrow(const std::array<double, 3> &from_m, const std::array<double, 3> &to_m, double radius_m,
                              const Rgba &c) {
  mjvGeom g;
  const float rgba[4] = {c.r, c.g, c.b, c.a};
  mjv_initGeom(&g, mjGEOM_ARROW, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(&g, mjGEOM_ARROW, radius_m, from_m[0], from_m[1], from_m[2], to_m[0], to_m[1], to_m[2]);
  g.emission = 0.7f;  // nearly flat colour: the legend's colour is the arrow's on screen
  g.specular = 0.1f;
  g.category = mjCAT_DECOR;
  impl_->overlays.push_back(g);
}

void SceneRenderer::add_plane(const std::array<double, 3> &centre_m, const std::array<double, 3> &normal,
                              double half_x_m, double half_y_m, const Rgba &c) {
  mjvGeom g;
  const float rgba[4] = {c.r, c.g, c.b, c.a};
  const mjtNum size[3] = {half_x_m, half_y_m, 0.002};
  mjtNum mat[9];
  frame_from_normal(normal, mat);
  mjv_initGeom(&g, mjGEOM_BOX, size, centre_m.data(), mat, rgba);
  g.emission = 0.4f;
  g.category = mjCAT_DECOR;
  impl_->overlays.push_back(g);
}

void SceneRenderer::update_kinematics() { mj_kinematics(impl_->m, impl_->d); }

void SceneRenderer::render(std::vector<uint8_t> &rgb) {
  Impl &s = *impl_;
  update_kinematics();
  mj_camlight(s.m, s.d);
  s.cam.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) s.cam.lookat[k] = camera_.lookat_m[static_cast<size_t>(k)];
  s.cam.distance = camera_.distance_m;
  s.cam.azimuth = camera_.azimuth_deg;
  s.cam.elevation = camera_.elevation_deg;
  mjv_updateScene(s.m, s.d, &s.opt, nullptr, &s.cam, mjCAT_ALL, &s.scn);
  add_sun(s.scn);
  for (const mjvGeom &g : s.overlays) {
    if (s.scn.ngeom >= s.scn.maxgeom) break;
    s.scn.geoms[s.scn.ngeom++] = g;
  }
  s.overlays.clear();
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &s.scn, &s.con);
  const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_);
  std::vector<uint8_t> bottom_up(n * 3);
  mjr_readPixels(bottom_up.data(), s.depth.data(), viewport, &s.con);
  rgb.resize(n * 3);
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    const size_t src = static_cast<size_t>(height_ - 1 - y);
    // Sky where nothing was drawn (depth at the far plane): a vertical gradient.
    for (int x = 0; x < width_; ++x) {
      const size_t i = src * static_cast<size_t>(width_) + static_cast<size_t>(x);
      uint8_t *out = rgb.data() + static_cast<size_t>(y) * row + 3 * static_cast<size_t>(x);
      if (s.depth[i] >= 1.0f) {
        const double f = static_cast<double>(y) / height_;
        out[0] = static_cast<uint8_t>(200 + 40 * f);
        out[1] = static_cast<uint8_t>(214 + 30 * f);
        out[2] = static_cast<uint8_t>(232 + 18 * f);
      } else {
        for (int k = 0; k < 3; ++k) out[k] = bottom_up[3 * i + static_cast<size_t>(k)];
      }
    }
  }
}

std::vector<SceneRenderer::BodyPose> SceneRenderer::body_poses() {
  Impl &s = *impl_;
  update_kinematics();
  std::vector<BodyPose> out;
  for (int b = 1; b < s.m->nbody; ++b) {
    const char *name = mj_id2name(s.m, mjOBJ_BODY, b);
    BodyPose p;
    p.name = name ? name : "body" + std::to_string(b);
    for (int k = 0; k < 3; ++k) p.pos_m[static_cast<size_t>(k)] = s.d->xpos[3 * b + k];
    for (int k = 0; k < 4; ++k) p.quat_wxyz[static_cast<size_t>(k)] = s.d->xquat[4 * b + k];
    out.push_back(p);
  }
  return out;
}

std::vector<SceneRenderer::GeomInfo> SceneRenderer::geoms() const {
  const mjModel *m = impl_->m;
  std::vector<GeomInfo> out;
  for (int g = 0; g < m->ngeom; ++g) {
    static const char *kTypes[] = {"plane", "hfield", "sphere", "capsule", "ellipsoid", "cylinder", "box", "mesh"};
    const int type = m->geom_type[g];
    GeomInfo info;
    const char *name = mj_id2name(m, mjOBJ_GEOM, g);
    const int body = m->geom_bodyid[g];
    const char *bname = mj_id2name(m, mjOBJ_BODY, body);
    info.name = name ? name : "geom" + std::to_string(g);
    info.body = body == 0 ? "world" : (bname ? bname : "body" + std::to_string(body));
    info.type = type >= 0 && type < 8 ? kTypes[type] : "unknown";
    for (size_t k = 0; k < 3; ++k) info.size[k] = m->geom_size[3 * g + static_cast<int>(k)];
    for (size_t k = 0; k < 3; ++k) info.pos_m[k] = m->geom_pos[3 * g + static_cast<int>(k)];
    for (size_t k = 0; k < 4; ++k) info.quat_wxyz[k] = m->geom_quat[4 * g + static_cast<int>(k)];
    for (size_t k = 0; k < 4; ++k) info.rgba[k] = m->geom_rgba[4 * g + static_cast<int>(k)];
    out.push_back(info);
  }
  return out;
}

}  // namespace sf::render
