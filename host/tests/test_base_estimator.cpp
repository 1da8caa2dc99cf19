// The contact-aided InEKF on synthetic data with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sf/host/base_estimator.h"

namespace sf::host {
namespace {

constexpr double kDt = 0.0025, kG = 9.80665;
using Legs = std::array<LegMeasurement, kNumLegs>;

// Ankle positions of a standing robot in the base frame.
std::array<Eigen::Vector3d, kNumLegs> stance_feet() {
  return {Eigen::Vector3d(0.35, 0.2, -0.45), Eigen::Vector3d(0.35, -0.2, -0.45), Eigen::Vector3d(-0.35, 0.2, -0.45),
          Eigen::Vector3d(-0.35, -0.2, -0.45)};
}

Legs legs_at(const Eigen::Matrix3d &r_wb, const Eigen::Vector3d &p_wb, bool contact,
             const std::array<Eigen::Vector3d, kNumLegs> &feet_w) {
  Legs l;
  for (int i = 0; i < kNumLegs; ++i) {
    l[i].ankle_pos_b = r_wb.transpose() * (feet_w[i] - p_wb);
    l[i].valid = true;
    l[i].contact = contact;
  }
  return l;
}

ImuSample still_sample(const Eigen::Vector3d &accel_bias = Eigen::Vector3d::Zero()) {
  ImuSample s;
  s.accel_mps2 = Eigen::Vector3d(0.0, 0.0, kG) + accel_bias;
  return s;
}

// Initialises a filter on a still, level robot standing at the origin.
void initialise(BaseEstimator &f, double &t, const Legs &legs) {
  for (int k = 0; k < f.settings().init_samples; ++k, t += kDt) f.propagate(still_sample(), t, legs);
  ASSERT_TRUE(f.initialised());
}

TEST(BaseEstimator, ImuOnlyPropagationFollowsAnAnalyticTrajectory) {
  // Constant yaw rate and constant world acceleration from rest: R(t) = Rz(w t),
  // v = a t, p = a t^2 / 2, specific force f = R^T (a - g).
  BaseEstimator f;
  double t = 0.0;
  Legs none;
  initialise(f, t, none);
  const double w = 0.5;
  const Eigen::Vector3d a_w(0.3, -0.2, 0.1), g(0, 0, -kG);
  const double t0 = t - kDt;  // the last initialisation sample
  for (int k = 1; k <= 400; ++k) {
    const double tau = k * kDt;
    // The sample over [tau - dt, tau]: rate exact; force at the interval's start attitude
    // (the integrator's convention) so the test isolates the filter's own integration.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(w * (tau - kDt), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ImuSample s;
    s.gyro_radps = Eigen::Vector3d(0, 0, w);
    s.accel_mps2 = r.transpose() * (a_w - g);
    ASSERT_TRUE(f.propagate(s, t0 + tau, none));
  }
  const BaseEstimate e = f.estimate();
  const double T = 1.0;
  const Eigen::Matrix3d r_true = Eigen::AngleAxisd(w * T, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((e.quat_wb.toRotationMatrix() - r_true).norm(), 1e-9);
  EXPECT_LT((e.linvel_w - a_w * T).norm(), 1e-9);
  EXPECT_LT((e.pos_w - 0.5 * a_w * T * T).norm(), 1e-9);
}

TEST(BaseEstimator, KinematicCorrectionsRemoveThePositionErrorOfABiasedAccelerometer) {
  // An accelerometer bias the filter does not know (0.05 m/s^2 in x): dead reckoning drifts
  // 0.5 * 0.05 * 5^2 = 0.6 m in 5 s; four stance legs keep the estimate within millimetres.
  const Eigen::Vector3d bias(0.05, 0.0, 0.0);
  const auto feet_b = stance_feet();
  std::array<Eigen::Vector3d, kNumLegs> feet_w = feet_b;
  const Legs stance = legs_at(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true, feet_w);
  BaseEstimator aided, dead;
  double t = 0.0, t2 = 0.0;
  initialise(aided, t, stance);
  initialise(dead, t2, Legs{});
  for (int k = 0; k < 2000; ++k, t += kDt) {
    aided.propagate(still_sample(bias), t, stance);
    aided.correct(stance);
    dead.propagate(still_sample(bias), t, Legs{});
  }
  EXPECT_GT(dead.estimate().pos_w.norm(), 0.3);
  EXPECT_LT(aided.estimate().pos_w.norm(), 0.005);
  EXPECT_LT(aided.estimate().linvel_w.norm(), 0.005);
  // (At rest an x bias is indistinguishable from a pitch error: the filter splits it between
  // the two, so the bias itself is not asserted.)
  EXPECT_GT(aided.counters().updates, 7000u);
}

TEST(BaseEstimator, YawAndPositionCovarianceGrowWhileUnobservable) {
  const Legs stance = legs_at(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true, stance_feet());
  BaseEstimator f;
  double t = 0.0;
  initialise(f, t, stance);
  f.correct(stance);
  const double yaw0 = f.yaw_sd_rad(), pos0 = f.position_sd_m();
  double yaw_prev = yaw0;
  for (int k = 0; k < 4000; ++k, t += kDt) {
    f.propagate(still_sample(), t, stance);
    f.correct(stance);
    if (k % 400 == 399) {
      EXPECT_GT(f.yaw_sd_rad(), yaw_prev);  // grows every second, corrections or not
      yaw_prev = f.yaw_sd_rad();
    }
  }
  EXPECT_GT(f.yaw_sd_rad(), 1.5 * yaw0);
  EXPECT_GT(f.position_sd_m(), pos0);
  // Tilt stays observable (gravity + contacts): its sd does not grow.
  const double tilt_sd = std::sqrt(f.covariance()(0, 0));
  EXPECT_LT(tilt_sd, f.settings().init_tilt_sd_rad);
}

TEST(BaseEstimator, ChiSquareGateRejectsASlidingFoot) {
  auto feet_w = stance_feet();
  Legs stance = legs_at(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true, feet_w);
  BaseEstimator f;
  double t = 0.0;
  initialise(f, t, stance);
  for (int k = 0; k < 400; ++k, t += kDt) {
    f.propagate(still_sample(), t, stance);
    f.correct(stance);
  }
  ASSERT_EQ(f.counters().gated, 0u);
  // LF slides 5 cm forward over 10 ticks, the others stand: its innovations fail the gate
  // and the base estimate does not follow it.
  for (int k = 0; k < 30; ++k, t += kDt) {
    feet_w[0].x() += k < 10 ? 0.005 : 0.0;
    stance = legs_at(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true, feet_w);
    f.propagate(still_sample(), t, stance);
    f.correct(stance);
  }
  EXPECT_GT(f.counters().gated, 10u);
  EXPECT_GT(f.last_mahalanobis(0), f.settings().chi2_gate);
  EXPECT_LT(f.estimate().pos_w.norm(), 0.003);
  // Held out long enough, it is re-anchored where it stands now and used again.
  for (int k = 0; k < 60; ++k, t += kDt) {
    f.propagate(still_sample(), t, stance);
    f.correct(stance);
  }
  EXPECT_GE(f.counters().reanchored, 1u);
  EXPECT_LT(f.last_mahalanobis(0), f.settings().chi2_gate);
  EXPECT_NEAR(f.contact_point_w(0).x(), feet_w[0].x(), 0.005);
}

TEST(BaseEstimator, BadSamplesAreRejectedAndCountedAndTheFilterRunsOn) {
  const Legs stance = legs_at(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true, stance_feet());
  BaseEstimator f;
  double t = 0.0;
  initialise(f, t, stance);
  ImuSample nan = still_sample();
  nan.gyro_radps.x() = std::nan("");
  ImuSample inf = still_sample();
  inf.accel_mps2.z() = std::numeric_limits<double>::infinity();
  ImuSample sat = still_sample();
  sat.saturated = true;
  ImuSample err = still_sample();
  err.device_error = true;
  ImuSample wild = still_sample();
  wild.gyro_radps.y() = 1e4;
  for (const ImuSample &s : {nan, inf, sat, err, wild}) {
    EXPECT_FALSE(f.propagate(s, t += kDt, stance));
  }
  const auto &c = f.counters().imu_rejected;
  EXPECT_EQ(c[static_cast<size_t>(ImuReject::kNonFinite)], 2u);
  EXPECT_EQ(c[static_cast<size_t>(ImuReject::kSaturated)], 1u);
  EXPECT_EQ(c[static_cast<size_t>(ImuReject::kDeviceError)], 1u);
  EXPECT_EQ(c[static_cast<size_t>(ImuReject::kImplausible)], 1u);
  EXPECT_TRUE(f.estimate().pos_w.allFinite());
  EXPECT_TRUE(f.covariance().allFinite());
  // A gap (missing frames): not integrated across, counted, then it carries on.
  EXPECT_FALSE(f.propagate(still_sample(), t += 0.1, stance));
  EXPECT_EQ(f.counters().long_gaps, 1u);
  EXPECT_TRUE(f.propagate(still_sample(), t += kDt, stance));
  // A leg without valid kinematics (encoder jump) leaves the contact set.
  Legs two = stance;
  two[1].valid = false;
  f.correct(two);
  EXPECT_FALSE(f.contact_active(1));
  EXPECT_TRUE(f.contact_active(0));
}

TEST(BaseEstimator, InitialisesTiltFromGravityWithYawZeroAndTheImuLeverArm) {
  BaseEstimatorSettings s;
  s.r_bi = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // ANYmal's imu_link
  s.p_bi = Eigen::Vector3d(0.2488, 0.00835, 0.04628);
  BaseEstimator f(s);
  // Base pitched 10 deg nose down and yawed 40 deg: the IMU sees gravity tilted.
  const Eigen::Matrix3d r_wb =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.1745, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  ImuSample imu;
  imu.accel_mps2 = (r_wb * s.r_bi).transpose() * Eigen::Vector3d(0, 0, kG);
  double t = 0.0;
  for (int k = 0; k < s.init_samples; ++k) f.propagate(imu, t += kDt, Legs{});
  ASSERT_TRUE(f.initialised());
  const BaseEstimate e = f.estimate();
  const Eigen::Matrix3d r = e.quat_wb.toRotationMatrix();
  // tilt: gravity seen in the base frame
  EXPECT_NEAR((r.transpose() * Eigen::Vector3d::UnitZ()).dot(r_wb.transpose() * Eigen::Vector3d::UnitZ()), 1.0, 1e-9);
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), 0.0, 1e-9);  // yaw 0
  EXPECT_LT(e.pos_w.norm(), 1e-12);
  // A moving robot does not initialise: the window restarts.
  BaseEstimator g(s);
  ImuSample shaking = imu;
  shaking.gyro_radps = Eigen::Vector3d(0.5, 0, 0);
  for (int k = 0; k < 100; ++k) g.propagate(k % 2 ? imu : shaking, t += kDt, Legs{});
  EXPECT_FALSE(g.initialised());
}

}  // namespace
}  // namespace sf::host
