// Base state from the robot's own sensors: a contact-aided invariant EKF (Hartley, Ghaffari,
// Eustice, Grizzle, "Contact-aided invariant extended Kalman filtering for robot state
// estimation", IJRR 39(4), 2020), right-invariant form with IMU biases.
//
// State, in the IMU frame I (the URDF imu_link; the base B is a fixed transform away):
//   X = (R_WI, v_WI, p_WI, d_1 .. d_4) in SE_6(3), and the biases (b_g, b_a),
// d_i the world position of leg i's contact point: the ankle's centre of rotation (paper
// Sec. II-B), which stays put while the sole rolls on the ground. The error is right-invariant,
// X_hat = exp(xi) X, so the propagation Jacobian depends on the state only through the bias
// terms and a leg-kinematics measurement y_i = R^T (d_i - p) has H = [0 0 I .. -I_i ..].
// The covariance is 27 x 27 (9 base + 4 x 3 contact slots + 6 bias), fixed-size: a leg out of
// contact has its slot's rows and columns zero and takes no part (no allocation ever).
//
// Contacts come from the contact estimator (contact_estimator.h): a leg entering stance is
// added at p + R y_i with the covariance of p plus the kinematics noise; one leaving is
// marginalised out. A leg the contact estimator believes slipping gets its contact-point
// process noise and measurement noise inflated; any contact whose innovation fails the
// chi-square test (3 dof) is not used that tick, and one rejected for `reanchor_after`
// ticks in a row is re-anchored where the kinematics put it.
// Yaw and absolute position are unobservable: their covariance grows and the test checks so.
//
// Initialisation: from the first `init_samples` IMU samples of a still robot (specific force
// within init_accel_tol of g, rate below init_gyro_tol, every leg's joints still: a
// horizontal acceleration barely changes |f|, so the legs vouch for it): roll and pitch from the mean
// specific force, yaw zero, base at the origin, velocity zero, gyro bias = the mean rate;
// contact points from the kinematics of the legs then in contact.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "sf/host/robot_params.h"

namespace sf::host {

constexpr int kEkfDim = 27;
using EkfMatrix = Eigen::Matrix<double, kEkfDim, kEkfDim>;
using EkfVector = Eigen::Matrix<double, kEkfDim, 1>;

struct ImuSample {
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();  // in I
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();  // specific force in I
  bool saturated = false;                                // an axis at full scale
  bool device_error = false;
};

// Why an IMU sample was not used (counted per reason).
enum class ImuReject { kNone, kNonFinite, kSaturated, kDeviceError, kImplausible, kCount };
const char *imu_reject_name(ImuReject r);

struct BaseEstimatorSettings {
  // Continuous-time noise densities (the IMU's datasheet, hil_sim/world/robot/anymal_sf.yaml)
  double gyro_noise_radps_per_sqrthz = 1.745e-4 * 2.0;  // x2: tick averaging, lever-arm model
  // The trunk's vibration on compliant contacts (0.1-0.2 m/s^2 standing, measured on the
  // bench) is far above the sensor's own noise: the filter's accelerometer noise covers it.
  double accel_noise_mps2_per_sqrthz = 0.01;
  double gyro_bias_rw_radps_per_sqrts = 4.8e-6 * 5.0;
  double accel_bias_rw_mps2_per_sqrts = 1.5e-5 * 5.0;
  // A stance foot's contact point wanders (rolling sole, compliance): a velocity random walk.
  double contact_noise_mps_per_sqrthz = 0.003;
  double slip_contact_noise_mps_per_sqrthz = 0.5;
  double kinematics_noise_m = 0.002;  // encoders + model error of the foot position
  double slip_kinematics_factor = 10.0;
  double chi2_gate = 16.27;  // 3 dof, p = 0.999
  int reanchor_after = 40;   // ticks of rejected updates before a contact is re-anchored
  // Initialisation
  int init_samples = 40;             // 0.1 s at 400 Hz
  double init_accel_tol_mps2 = 0.3;  // the trunk vibrates a little even standing
  double init_gyro_tol_radps = 0.05;
  double init_joint_rate_tol_radps = 0.1;
  // A robot that is still enough to start is not perfectly still: the tilt from the mean
  // specific force is uncertain by a degree or two; the accelerometer bias is known to its
  // datasheet's turn-on figure, which makes the tilt observable again at rest.
  double init_tilt_sd_rad = 0.03, init_yaw_sd_rad = 1e-4, init_velocity_sd_mps = 0.05, init_position_sd_m = 1e-4,
         init_gyro_bias_sd_radps = 5e-3, init_accel_bias_sd_mps2 = 0.02;
  double gravity_mps2 = 9.80665;
  double max_dt_s = 0.02;  // a longer gap between samples is not integrated (counted); the
  // attitude and velocity then grow as uncertain as a standing robot may move in the gap
  // (these rates), at most as at initialisation.
  double gap_rate_sd_radps = 0.03, gap_accel_sd_mps2 = 0.5;
  Eigen::Matrix3d r_bi = Eigen::Matrix3d::Identity();  // IMU axes in the base frame
  Eigen::Vector3d p_bi = Eigen::Vector3d::Zero();      // IMU position in the base frame
};

// One leg's input to the correction step: its contact point in the base frame B from the
// joint encoders (leg kinematics), and the contact estimator's verdict.
struct LegMeasurement {
  Eigen::Vector3d ankle_pos_b = Eigen::Vector3d::Zero();
  bool valid = false;    // kinematics usable (encoders fresh, no jump)
  bool contact = false;  // in stance
  bool slipping = false;
  bool joints_still = true;  // the leg's joint rates are near zero (initialisation)
};

struct BaseEstimate {
  Eigen::Vector3d pos_w = Eigen::Vector3d::Zero();  // base origin in W
  Eigen::Quaterniond quat_wb = Eigen::Quaterniond::Identity();
  Eigen::Vector3d linvel_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d angvel_b = Eigen::Vector3d::Zero();  // bias-corrected
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero(), accel_bias = Eigen::Vector3d::Zero();
};

struct BaseEstimatorCounters {
  std::array<uint64_t, static_cast<size_t>(ImuReject::kCount)> imu_rejected{};
  uint64_t propagations = 0, long_gaps = 0;
  uint64_t updates = 0, gated = 0, reanchored = 0, contacts_added = 0, contacts_removed = 0;
};

class BaseEstimator {
 public:
  explicit BaseEstimator(const BaseEstimatorSettings &s = BaseEstimatorSettings());

  // Checks a sample; kNone when it may be used.
  ImuReject check(const ImuSample &imu) const;
  // One IMU sample at t_s (seconds, monotonic). Before initialisation it is collected for
  // the initial state; `legs` give the initial contact points. Returns false when the
  // sample was rejected (counted) or the filter is not initialised yet.
  bool propagate(const ImuSample &imu, double t_s, const std::array<LegMeasurement, kNumLegs> &legs);
  // Contact bookkeeping and the kinematic corrections. No-op before initialisation.
  void correct(const std::array<LegMeasurement, kNumLegs> &legs);

  bool initialised() const { return initialised_; }
  void reset();
  BaseEstimate estimate() const;
  const EkfMatrix &covariance() const { return P_; }
  // Standard deviations for the health line: tilt (roll/pitch), yaw, position, velocity.
  double yaw_sd_rad() const;
  double tilt_sd_rad() const;  // the larger of roll and pitch (W axes)
  double position_sd_m() const;
  bool contact_active(int leg) const { return active_[static_cast<size_t>(leg)]; }
  const Eigen::Vector3d &contact_point_w(int leg) const { return d_[static_cast<size_t>(leg)]; }
  const BaseEstimatorCounters &counters() const { return counters_; }
  // Mahalanobis distance of each leg's last innovation (0 when none).
  double last_mahalanobis(int leg) const { return mahal_[static_cast<size_t>(leg)]; }
  const BaseEstimatorSettings &settings() const { return s_; }

 private:
  void initialise(const std::array<LegMeasurement, kNumLegs> &legs);
  void add_contact(int leg, const Eigen::Vector3d &y_i);
  void remove_contact(int leg);
  void apply_correction(const EkfVector &delta);
  Eigen::Vector3d ankle_in_imu(const LegMeasurement &m) const;

  BaseEstimatorSettings s_;
  bool initialised_ = false;
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero(), p_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, kNumLegs> d_{};
  Eigen::Vector3d bg_ = Eigen::Vector3d::Zero(), ba_ = Eigen::Vector3d::Zero();
  std::array<bool, kNumLegs> active_{}, slipping_{};
  std::array<int, kNumLegs> rejected_run_{};
  std::array<double, kNumLegs> mahal_{};
  EkfMatrix P_ = EkfMatrix::Zero();
  EkfMatrix A_, Phi_;  // work space of the propagation
  Eigen::Vector3d last_gyro_ = Eigen::Vector3d::Zero();
  double last_t_s_ = 0.0;
  bool have_t_ = false;
  // Initialisation window
  Eigen::Vector3d init_f_sum_ = Eigen::Vector3d::Zero(), init_w_sum_ = Eigen::Vector3d::Zero();
  int init_n_ = 0;
  BaseEstimatorCounters counters_;
};

}  // namespace sf::host
