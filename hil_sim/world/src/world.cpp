// Loading the model with its terrain, name lookups, placing the robot, stepping.
#include "sf/world/world.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "world_ids.hpp"

namespace sf::world {

const std::array<const char *, kJointsPerLeg> kJointNames = {"HAA", "HFE", "KFE"};

namespace {

constexpr const char *kTerrainMarker = "<!-- SF_TERRAIN -->";

std::string read_file(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WorldError("world: cannot read model file " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int require_id(const mjModel *m, int type, const std::string &name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw WorldError("world: model has no element named '" + name + "'");
  return id;
}

void rpy_quat(double roll, double pitch, double yaw, double q[4]) {
  // q = Rz(yaw) * Ry(pitch) * Rx(roll), the URDF/ROS convention
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  q[0] = cr * cp * cy + sr * sp * sy;
  q[1] = sr * cp * cy - cr * sp * sy;
  q[2] = cr * sp * cy + sr * cp * sy;
  q[3] = cr * cp * sy - sr * sp * cy;
}

}  // namespace

std::string default_model_path() {
  if (const char *env = std::getenv("SF_WORLD_MODEL")) return env;
  return SF_WORLD_MODEL_XML;  // set by CMake: the generated model in the build tree
}

World::World(const std::string &model_xml_path, const TerrainSpec &terrain, const StartPose &start)
    : terrain_(terrain), ids_(std::make_unique<Ids>()) {
  const std::string robot_xml = read_file(model_xml_path);
  if (robot_xml.find(kTerrainMarker) == std::string::npos)
    throw WorldError("world: " + model_xml_path + " lacks the terrain marker " + kTerrainMarker);
  std::array<double, 4> block_feet_xy{0.36, 0.2, -0.36, 0.2};
  if (terrain.type == TerrainType::blocks) {
    // The blocks go under two feet's nominal footholds: find them on flat ground first.
    TerrainSpec flat = terrain;
    flat.type = TerrainType::flat;
    World probe(model_xml_path, flat, start);
    const int second = terrain.block_side == BlockSide::front ? 1 : 2;  // RF or LH, with LF
    const FootTruth a = probe.foot(0), b = probe.foot(second);
    block_feet_xy = {a.ankle_pos_m[0], a.ankle_pos_m[1], b.ankle_pos_m[0], b.ankle_pos_m[1]};
  }
  std::string xml = robot_xml;
  xml.replace(xml.find(kTerrainMarker), std::strlen(kTerrainMarker), terrain_mjcf(terrain, block_feet_xy));
  load(xml);
  place(start);
}

World::~World() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void World::load(const std::string &xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char *name = "sf_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw WorldError("world: cannot create the MuJoCo VFS file");
  const int file = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[file], xml.data(), xml.size());
  char error[1024] = "";
  model_ = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model_) throw WorldError(std::string("world: MuJoCo rejected the model: ") + error);
  data_ = mj_makeData(model_);
  timestep_ns_ = static_cast<uint64_t>(std::llround(model_->opt.timestep * 1e9));

  const mjModel *m = model_;
  for (int l = 0; l < kLegs; ++l) {
    const std::string leg = kLegNames[l];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const std::string jn = leg + "_" + kJointNames[j];
      const int jid = require_id(m, mjOBJ_JOINT, jn);
      ids_->qpos[l * 3 + j] = m->jnt_qposadr[jid];
      ids_->dof[l * 3 + j] = m->jnt_dofadr[jid];
      ids_->actuator[l * 3 + j] = require_id(m, mjOBJ_ACTUATOR, jn);
    }
    Ids::Leg &g = ids_->legs[l];
    g.sole_geom = require_id(m, mjOBJ_GEOM, leg + "_sole");
    g.sole_body = require_id(m, mjOBJ_BODY, leg + "_sole");
    g.shank_site = require_id(m, mjOBJ_SITE, leg + "_shank_imu");  // axes of S
    const int pitch = require_id(m, mjOBJ_JOINT, leg + "_ANKLE_PITCH");
    const int roll = require_id(m, mjOBJ_JOINT, leg + "_ANKLE_ROLL");
    g.pitch_qpos = m->jnt_qposadr[pitch];
    g.roll_qpos = m->jnt_qposadr[roll];
    g.pitch_stop_rad = m->jnt_range[2 * pitch + 1];  // symmetric ranges (anymal_sf.yaml)
    g.roll_stop_rad = m->jnt_range[2 * roll + 1];
    g.foot_site = require_id(m, mjOBJ_SITE, leg + "_foot_frame");
    g.ft_site = require_id(m, mjOBJ_SITE, leg + "_ft");
    auto sensor = [&](const std::string &n) { return m->sensor_adr[require_id(m, mjOBJ_SENSOR, leg + n)]; };
    g.sole_acc = sensor("_sole_imu_acc");
    g.sole_gyro = sensor("_sole_imu_gyro");
    g.shank_acc = sensor("_shank_imu_acc");
    g.shank_gyro = sensor("_shank_imu_gyro");
    g.force = sensor("_ankle_force");
    g.torque = sensor("_ankle_torque");
    // The soles take the scenario's friction too (MuJoCo uses the larger of the two geoms').
    model_->geom_friction[3 * g.sole_geom] = terrain_.friction;
  }
  ids_->torso_acc = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "torso_imu_acc")];
  ids_->torso_gyro = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "torso_imu_gyro")];
  const int base_joint = require_id(m, mjOBJ_JOINT, "base");
  ids_->base_qpos = m->jnt_qposadr[base_joint];
  ids_->base_dof = m->jnt_dofadr[base_joint];
  ids_->base_body = m->jnt_bodyid[base_joint];
  if (terrain_.type == TerrainType::variable_pitch)
    ids_->variable_plank_mocap = m->body_mocapid[require_id(m, mjOBJ_BODY, kVariablePlankBody)];
}

double World::terrain_height(double x_m, double y_m) const {
  const mjtNum from[3] = {x_m, y_m, 3.0};
  const mjtNum down[3] = {0.0, 0.0, -1.0};
  mjtByte groups[mjNGROUP] = {};
  groups[kTerrainGeomGroup] = 1;
  int geom = -1;
  const mjtNum dist = mj_ray(model_, data_, from, down, groups, 1, -1, &geom);
  return dist < 0 ? std::numeric_limits<double>::quiet_NaN() : 3.0 - dist;
}

void World::place(const StartPose &start) {
  double *qpos = data_->qpos;
  for (int k = 0; k < kJoints; ++k) qpos[ids_->qpos[k]] = start.joints_rad[k];
  double roll = 0.0, pitch = 0.0, z = 1.0;
  for (int iteration = 0; iteration < 3; ++iteration) {
    qpos[ids_->base_qpos + 0] = start.base_x_m;
    qpos[ids_->base_qpos + 1] = start.base_y_m;
    qpos[ids_->base_qpos + 2] = z;
    rpy_quat(roll, pitch, start.base_yaw_rad, qpos + ids_->base_qpos + 3);
    mj_kinematics(model_, data_);
    update_terrain_motion();
    mj_kinematics(model_, data_);
    // Lowest point of each sole (a box corner) and the terrain height under it.
    std::array<double, kLegs> gap{}, tx{}, ty{}, tz{};
    for (int l = 0; l < kLegs; ++l) {
      const int g = ids_->legs[l].sole_geom;
      const double *c = data_->geom_xpos + 3 * g;
      const double *r = data_->geom_xmat + 9 * g;
      const double *h = model_->geom_size + 3 * g;
      double lowest = 1e9;
      for (int corner = 0; corner < 8; ++corner) {
        const double sx = (corner & 1) ? h[0] : -h[0], sy = (corner & 2) ? h[1] : -h[1];
        const double sz = (corner & 4) ? h[2] : -h[2];
        lowest = std::min(lowest, c[2] + r[6] * sx + r[7] * sy + r[8] * sz);
      }
      tx[l] = c[0];
      ty[l] = c[1];
      tz[l] = terrain_height(c[0], c[1]);
      if (std::isnan(tz[l])) throw WorldError(std::string("world: no terrain under foot ") + kLegNames[l]);
      gap[l] = lowest - tz[l];
    }
    if (start.fit_base_to_terrain && iteration == 0) {
      // Least-squares plane gap = a + b u + c v through the four sole gaps of the level base
      // (u, v: the base's forward and left axes); tilting the base by the plane's slopes
      // makes the gaps equal. Done once: iterating it on a V would walk the feet up the
      // steeper plank (tilting moves them along the slope), a runaway, not a fit.
      const double cy = std::cos(start.base_yaw_rad), sy = std::sin(start.base_yaw_rad);
      std::array<double, kLegs> u{}, v{};
      double mu = 0, mv = 0, mg = 0;
      for (int l = 0; l < kLegs; ++l) {
        u[l] = cy * tx[l] + sy * ty[l];
        v[l] = -sy * tx[l] + cy * ty[l];
        mu += u[l] / kLegs;
        mv += v[l] / kLegs;
        mg += gap[l] / kLegs;
      }
      double suu = 0, suv = 0, svv = 0, sug = 0, svg = 0;
      for (int l = 0; l < kLegs; ++l) {
        const double du = u[l] - mu, dv = v[l] - mv, dg = gap[l] - mg;
        suu += du * du;
        suv += du * dv;
        svv += dv * dv;
        sug += du * dg;
        svg += dv * dg;
      }
      const double det = suu * svv - suv * suv;
      const double b = (sug * svv - svg * suv) / det, c = (svg * suu - sug * suv) / det;
      pitch += std::atan(b);  // front gaps larger: nose down
      roll -= std::atan(c);   // left gaps larger: left side down
    }
    z -= *std::min_element(gap.begin(), gap.end()) - start.clearance_m;
  }
  qpos[ids_->base_qpos + 2] = z;
  mj_forward(model_, data_);
}

void World::update_terrain_motion() {
  if (ids_->variable_plank_mocap < 0) return;
  const double slope = variable_slope_deg(terrain_, data_->time);
  variable_plank_pose(terrain_, slope, data_->mocap_pos + 3 * ids_->variable_plank_mocap,
                      data_->mocap_quat + 4 * ids_->variable_plank_mocap);
}

void World::set_joint_torques(const JointArray &torque_nm) {
  for (int k = 0; k < kJoints; ++k) data_->ctrl[ids_->actuator[k]] = torque_nm[k];
}

void World::step() {
  update_terrain_motion();
  mj_step(model_, data_);
  ++steps_;
  if (mju_isBad(data_->qacc[0]) || data_->warning[mjWARN_BADQACC].number > 0)
    throw WorldError("world: the simulation diverged at t = " + std::to_string(data_->time));
}

double World::total_mass_kg() const {
  double mass = 0.0;
  for (int b = 0; b < model_->nbody; ++b) mass += model_->body_mass[b];
  return mass;
}

JointTruth World::joints() const {
  JointTruth j;
  for (int k = 0; k < kJoints; ++k) {
    j.position_rad[k] = data_->qpos[ids_->qpos[k]];
    j.velocity_radps[k] = data_->qvel[ids_->dof[k]];
    j.torque_nm[k] = data_->actuator_force[ids_->actuator[k]];
  }
  return j;
}

ImuTruth World::torso_imu() const {
  ImuTruth t;
  for (int i = 0; i < 3; ++i) {
    t.specific_force_mps2[i] = data_->sensordata[ids_->torso_acc + i];
    t.angular_rate_radps[i] = data_->sensordata[ids_->torso_gyro + i];
  }
  return t;
}

double World::model_numeric(const std::string &name) const {
  const int id = mj_name2id(model_, mjOBJ_NUMERIC, name.c_str());
  if (id < 0 || model_->numeric_size[id] < 1)
    throw WorldError("world: the model has no numeric '" + name + "' (rebuild it: build_mjcf.py)");
  return model_->numeric_data[model_->numeric_adr[id]];
}

BaseTruth World::base() const {
  BaseTruth b;
  const double *q = data_->qpos + ids_->base_qpos;
  const double *v = data_->qvel + ids_->base_dof;
  for (int i = 0; i < 3; ++i) {
    b.pos_m[i] = q[i];
    b.linvel_world_mps[i] = v[i];       // free joint: linear velocity in world axes
    b.angvel_body_radps[i] = v[3 + i];  // and angular velocity in body axes
  }
  for (int i = 0; i < 4; ++i) b.quat[i] = q[3 + i];
  return b;
}

}  // namespace sf::world
