// The bench's physical world: MuJoCo 2.2.2 with ANYmal C on sensorized feet (the MJCF built
// by model/build_mjcf.py) and one terrain. Everything is addressed by name (joints
// <LEG>_<HAA|HFE|KFE>, sites <LEG>_sole_imu, ...), never by MuJoCo index.
// Leg order everywhere: the protocol's feet (sf::proto::kFeetNames, foot node = leg + 1); joint order HAA, HFE, KFE.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "sf/protocol.hpp"
#include "sf/world/terrain.hpp"

struct mjModel_;
struct mjData_;

namespace sf::world {

// The legs are the protocol's feet, in its order (leg k is foot node k + 1); the model's
// bodies, joints and sites are named after them.
constexpr int kLegs = sf::proto::kNumFeet;
constexpr int kJointsPerLeg = 3;
constexpr int kJoints = kLegs * kJointsPerLeg;
inline constexpr const std::array<const char *, kLegs> &kLegNames = sf::proto::kFeetNames;
extern const std::array<const char *, kJointsPerLeg> kJointNames;  // HAA HFE KFE

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // w x y z
using JointArray = std::array<double, kJoints>;

class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StartPose {
  double base_x_m = 0.0, base_y_m = 0.0, base_yaw_rad = 0.0;
  JointArray joints_rad{};     // LF HAA HFE KFE, RF ..., LH ..., RH ...
  double clearance_m = 0.005;  // lowest sole above the terrain at t = 0
  // Roll and pitch of the base from a plane fitted to the terrain under the feet, so that the
  // robot lands on all four soles; false keeps the base level.
  bool fit_base_to_terrain = true;
};

// What the sensors of one foot would read if they were ideal, at the last physics step.
struct FootTruth {
  Vec3 sole_specific_force_mps2{}, sole_angular_rate_radps{};    // sole IMU, axes of F
  Vec3 shank_specific_force_mps2{}, shank_angular_rate_radps{};  // shank IMU, axes of S
  // Wrench the foot (ankle cross + sole) exerts on the shank, at the ankle centre, in F:
  // Fx Fy Fz [N] Mx My Mz [Nm]. Standing: Fz > 0 (the ground pushes the leg up).
  std::array<double, 6> wrench{};
  Quat sole_quat{1, 0, 0, 0};   // orientation of F in the world
  Quat shank_quat{1, 0, 0, 0};  // orientation of S in the world
  Vec3 ankle_pos_m{};           // ankle centre in the world
  Vec3 sole_pos_m{};            // origin of the sole body (the ankle centre) in the world
  double ankle_pitch_rad = 0.0, ankle_roll_rad = 0.0;
  double ankle_pitch_stop_rad = 0.0, ankle_roll_stop_rad = 0.0;  // the model's end stops (+-)
  // Contact of the sole with the terrain: force-weighted mean normal (out of the terrain)
  // and point, total normal force, and the whole contact force (normal and friction) the
  // terrain exerts on the sole, world axes.
  bool in_contact = false;
  Vec3 contact_normal{0, 0, 1};
  Vec3 contact_point_m{};
  double normal_force_n = 0.0;
  Vec3 contact_force_n{};
};

struct BaseTruth {
  Vec3 pos_m{};
  Quat quat{1, 0, 0, 0};
  Vec3 linvel_world_mps{};   // of the base origin, world axes
  Vec3 angvel_body_radps{};  // base axes
};

// Ideal torso IMU at the model's site torso_imu (the URDF imu_link), in its axes.
struct ImuTruth {
  Vec3 specific_force_mps2{}, angular_rate_radps{};
};

struct JointTruth {
  JointArray position_rad{}, velocity_radps{}, torque_nm{};
};

class World {
 public:
  World(const std::string &model_xml_path, const TerrainSpec &terrain, const StartPose &start);
  ~World();
  World(const World &) = delete;
  World &operator=(const World &) = delete;

  // Commanded drive torques, held until the next call; the motors clamp them to +-80 Nm.
  void set_joint_torques(const JointArray &torque_nm);
  // One physics step of timestep_ns().
  void step();

  uint64_t time_ns() const { return steps_ * timestep_ns_; }
  uint64_t timestep_ns() const { return timestep_ns_; }
  uint64_t steps() const { return steps_; }

  JointTruth joints() const;
  BaseTruth base() const;
  FootTruth foot(int leg) const;
  ImuTruth torso_imu() const;
  // A <numeric> field of the model (sensor parameters, build_mjcf.py); throws WorldError
  // naming it when the model has none.
  double model_numeric(const std::string &name) const;
  // Terrain height under (x, y): a ray cast down onto the terrain geoms; NaN if none.
  double terrain_height(double x_m, double y_m) const;
  double total_mass_kg() const;
  const TerrainSpec &terrain() const { return terrain_; }

  const mjModel_ *model() const { return model_; }
  mjData_ *data() { return data_; }

 private:
  struct Ids;
  void load(const std::string &xml);
  void place(const StartPose &start);
  void update_terrain_motion();

  TerrainSpec terrain_;
  mjModel_ *model_ = nullptr;
  mjData_ *data_ = nullptr;
  std::unique_ptr<Ids> ids_;
  uint64_t timestep_ns_ = 0;
  uint64_t steps_ = 0;
};

// The model file the build generated (build tree), unless SF_WORLD_MODEL overrides it.
std::string default_model_path();

}  // namespace sf::world
