// footd's state estimation stage: the robot's own sensors -> per-leg contact and slip ->
// base state. Each tick it takes the torso IMU sample and the joint encoders from the robot
// bus and the feet's force and contact flag from the foot bus, runs the contact HMM in both
// variants (with the foot's force sensing, and from kinematics/dynamics only), propagates the
// invariant EKF with the IMU and corrects it with the legs the chosen variant finds in stance.
//
// The one interface the controller reads its base state through is control_state(): the
// joints from the bus with the base from the estimate (estimation.base_source: estimate,
// the default) or the bench's diagnostic BaseStatePose/Twist (base_source: bus, which needs
// the scenario key robot_bus.base_state: truth). The estimator runs in both cases, so its
// error against the bus base state is known whenever the bench sends one.
//
// Bad input is an event, logged with its reason and counted: a rejected IMU sample (NaN/Inf,
// saturated, device error, implausible), a missing IMU frame, an encoder jump (the leg's
// kinematics are not used that tick), a stale or faulted foot (its force and flag are left
// out; the kinematics still count). A torso IMU silent longer than imu_max_age_ticks is lost:
// base_usable() goes false and footd enters its safe mode until samples are back.
#pragma once

#include <array>
#include <cstdint>

#include "sf/host/base_estimator.h"
#include "sf/host/contact_estimator.h"
#include "sf/host/foot_driver.h"
#include "sf/host/robot_bus.h"
#include "sf/host/robot_model.h"

namespace sf::host {

class Logger;

enum class BaseSource { kEstimate, kBus };
const char *base_source_name(BaseSource s);

struct EstimationSettings {
  BaseSource source = BaseSource::kEstimate;
  ContactVariant variant = ContactVariant::kFootSensor;  // which contact estimate feeds the filter
  std::string imu_frame = "imu_link";
  uint32_t imu_max_age_ticks = 24;  // 60 ms at 400 Hz (kinematics bridge it), then safe mode
  double encoder_jump_rad = 0.2;    // a joint moving more in one tick (80 rad/s) is a glitch
  // The controller takes over from the joint hold only once the tilt is known this well: a
  // robot still enough to initialise may still be settling, and the standing controller
  // keeps the roll and pitch it starts from.
  double ready_tilt_sd_rad = 0.005;
  // Once it was ready, the estimate is degraded (footd's safe mode) only above this (a
  // hysteresis: a short IMU gap of a standing robot does not stop the controller).
  double degraded_tilt_sd_rad = 0.01;
  BaseEstimatorSettings filter;  // r_bi, p_bi are set from the model's imu_frame
  ContactEstimatorSettings contact;
};

struct EstimationCounters {
  uint64_t imu_missing_ticks = 0;  // a tick without a new TorsoImu sample
  uint64_t imu_losses = 0;         // ... for longer than imu_max_age_ticks
  uint64_t encoder_jumps = 0;
  uint64_t foot_evidence_dropped = 0;  // leg-ticks without usable force/flag
};

// The estimate against the bus's base state (diagnosis), W of the estimate aligned to the
// bus's world at initialisation (yaw and origin).
struct EstimateError {
  bool known = false;
  double position_m = 0.0, yaw_rad = 0.0, tilt_rad = 0.0, velocity_mps = 0.0;
};

class StateEstimation {
 public:
  StateEstimation(const EstimationSettings &s, RobotModel &model, Logger &log);

  // One control tick. `expected_stance`: the controller's contact plan. No heap.
  void update(uint32_t tick, double t_s, RobotBus &bus, const FootDriver &feet,
              const std::array<bool, kNumLegs> &expected_stance);

  // The base is known (filter initialised, IMU not lost), or the bus provides it (source bus).
  bool base_usable() const;
  // Usable and converged (tilt sd below ready_tilt_sd_rad): the controller may take over.
  bool base_ready() const;
  // It was ready once and is not now (e.g. the attitude after a torso IMU gap): footd treats
  // this as a lost robot state (safe mode) until the estimate has converged again.
  bool base_degraded() const;
  bool imu_lost() const { return imu_lost_; }
  const RobotState &control_state() const { return control_; }
  const BaseEstimator &filter() const { return filter_; }
  const LegContact &contact(ContactVariant v, int leg) const;
  const BodyLegKinematics &body_kinematics() const { return body_; }
  const EstimationCounters &counters() const { return counters_; }
  const EstimateError &error() const { return error_; }
  const EstimationSettings &settings() const { return s_; }

 private:
  void check_encoders(const RobotState &joints, std::array<bool, kNumLegs> &leg_ok);
  void update_contacts(const FootDriver &feet, const std::array<bool, kNumLegs> &expected,
                       const std::array<bool, kNumLegs> &leg_ok, const RobotState &joints);
  void compare_with_bus(const RobotBus &bus);
  void log_imu_reject(ImuReject why, double t_s);

  EstimationSettings s_;
  RobotModel &model_;
  Logger &log_;
  BaseEstimator filter_;
  std::array<LegContactEstimator, kNumLegs> sensor_contact_, kinematic_contact_;
  BodyLegKinematics body_;
  std::array<LegMeasurement, kNumLegs> legs_{};
  RobotState control_;
  std::array<double, kNumJoints> last_q_{};
  bool have_q_ = false;
  bool imu_lost_ = false, had_imu_ = false, ready_once_ = false;
  std::array<double, static_cast<size_t>(ImuReject::kCount)> last_reject_log_s_{};
  EstimationCounters counters_;
  // Alignment of the estimate's W to the bus's world (diagnosis).
  bool aligned_ = false;
  Eigen::Matrix3d align_r_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d align_p_ = Eigen::Vector3d::Zero();
  EstimateError error_;
};

}  // namespace sf::host
