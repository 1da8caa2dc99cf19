// Drift correction (eq. 3-6), surface frames and the plane fit of the standard controller.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sf/host/drift_correction.h"
#include "sf/host/plane_fit.h"
#include "sf/host/stance_normal.h"

namespace sf::host {
namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kDeg = M_PI / 180.0;

Matrix3d rx(double a) { return AngleAxisd(a, Vector3d::UnitX()).matrix(); }
Matrix3d ry(double a) { return AngleAxisd(a, Vector3d::UnitY()).matrix(); }
Matrix3d rz(double a) { return AngleAxisd(a, Vector3d::UnitZ()).matrix(); }

double angle_between(const Matrix3d &a, const Matrix3d &b) { return AngleAxisd(a.transpose() * b).angle(); }

struct Case {
  Matrix3d r_ws, r_wf, r_w1f;
  double pitch, roll, yaw;
};

Case make_case(const Matrix3d &r_ws, double pitch, double roll, double yaw) {
  Case c{r_ws, r_ws * ry(pitch) * rx(roll), Matrix3d(), pitch, roll, yaw};
  c.r_w1f = rz(-yaw) * c.r_wf;  // the filter's W' lags W by the drift yaw
  return c;
}

TEST(DriftCorrection, RandomRotationsRecoverAnkleAnglesAndYaw) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  DriftCorrector corrector;
  int corrected = 0, ambiguous = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const Matrix3d r_ws = Quaterniond::UnitRandom().toRotationMatrix();
    const Case c = make_case(r_ws, 25.0 * kDeg * u(rng), 15.0 * kDeg * u(rng), M_PI * u(rng));
    AnkleSolution sol[2];
    ASSERT_TRUE(solve_ankle_constraint(c.r_ws, c.r_w1f, AnkleLimits{}, sol));
    // Both are exact solutions of eq. 6; one of them is the true configuration.
    bool found_truth = false;
    for (const AnkleSolution &s : sol) {
      const Matrix3d lhs = c.r_ws * ry(s.pitch_rad) * rx(s.roll_rad);
      const Matrix3d rhs = rz(s.yaw_rad) * c.r_w1f;
      EXPECT_LT((lhs - rhs).norm(), 1e-6) << "case " << i;
      if (std::abs(s.pitch_rad - c.pitch) < 1e-6 && std::abs(s.roll_rad - c.roll) < 1e-6 &&
          std::abs(std::remainder(s.yaw_rad - c.yaw, 2 * M_PI)) < 1e-6) {
        found_truth = true;
      }
    }
    EXPECT_TRUE(found_truth) << "case " << i;
    corrector.reset();
    const DriftResult r = corrector.update(Quaterniond(c.r_ws), Quaterniond(c.r_w1f));
    if (r.status == DriftStatus::kCorrected) {
      ++corrected;
      EXPECT_NEAR(std::remainder(r.yaw_drift_rad - c.yaw, 2 * M_PI), 0.0, 1e-6);
      EXPECT_LT(angle_between(r.q_wf.toRotationMatrix(), c.r_wf), 1e-6);
    } else {
      ASSERT_EQ(r.status, DriftStatus::kAmbiguous) << "truth is within limits, case " << i;
      ++ambiguous;
      EXPECT_EQ(r.yaw_drift_rad, 0.0);  // not corrected
    }
  }
  // The second solution is almost always far outside the ankle's range of motion.
  EXPECT_GT(corrected, n * 9 / 10);
  EXPECT_EQ(corrected + ambiguous, n);
}

TEST(DriftCorrection, NearSingularFootPointingVerticalIsNotCorrected) {
  DriftCorrector corrector;
  // Establish a drift estimate from a regular pose first.
  const Case good = make_case(rz(0.4) * ry(0.3), 0.1, 0.05, 0.7);
  ASSERT_EQ(corrector.update(Quaterniond(good.r_ws), Quaterniond(good.r_w1f)).status, DriftStatus::kCorrected);
  ASSERT_NEAR(corrector.yaw_drift_rad(), 0.7, 1e-9);
  // Foot x axis exactly vertical: R_WS Ry(pitch) e_x = -e_z when R_WS = Ry(pi/2 - pitch).
  for (double offset : {0.0, 1e-9, 1e-8}) {
    const double pitch = 10.0 * kDeg;
    const Case c = make_case(rz(1.0) * ry(M_PI / 2 - pitch + offset), pitch, 5 * kDeg, -0.4);
    const DriftResult r = corrector.update(Quaterniond(c.r_ws), Quaterniond(c.r_w1f));
    EXPECT_EQ(r.status, DriftStatus::kSingular) << offset;
    EXPECT_NEAR(r.yaw_drift_rad, 0.7, 1e-12) << "held";
    EXPECT_TRUE(r.q_wf.coeffs().allFinite());
    EXPECT_LT(angle_between(r.q_wf.toRotationMatrix(), rz(0.7) * c.r_w1f), 1e-12);
  }
}

TEST(DriftCorrection, CloseToSingularStillSolvesAccurately) {
  DriftCorrector corrector;
  const double pitch = -8.0 * kDeg;
  const Case c = make_case(rz(-2.0) * ry(M_PI / 2 - pitch - 1e-3), pitch, 12 * kDeg, 0.25);
  const DriftResult r = corrector.update(Quaterniond(c.r_ws), Quaterniond(c.r_w1f));
  ASSERT_NE(r.status, DriftStatus::kSingular);
  bool found = false;
  for (const AnkleSolution &s : r.solutions) {
    found |= std::abs(std::remainder(s.yaw_rad - 0.25, 2 * M_PI)) < 1e-6 && std::abs(s.pitch_rad - pitch) < 1e-6;
  }
  EXPECT_TRUE(found);
}

TEST(DriftCorrection, BothSolutionsWithinLimitsLeavesDriftUncorrected) {
  // The two yaw roots merge where d/dyaw (s_y . Rz(yaw) f_x) = 0, i.e. where the ankle's
  // pitched z axis a_z = R_WS [sin p, 0, cos p] is horizontal (foot on its side). With
  // R_WS Ry(p) = Rz(a) Ry(pi/2 + off) Rz(pi/4), a_z is horizontal at off = 0 while neither
  // the shank y axis nor the foot x axis is vertical (that would be the singular case). Near
  // there both roots give ankle angles inside the limits: the drift must not be corrected.
  DriftCorrector corrector;
  const Case good = make_case(ry(0.2), 0.0, 0.0, -0.3);
  ASSERT_EQ(corrector.update(Quaterniond(good.r_ws), Quaterniond(good.r_w1f)).status, DriftStatus::kCorrected);
  for (double pitch : {-10.0 * kDeg, 0.0, 12.0 * kDeg}) {
    for (double off : {0.0, 0.2 * kDeg, -0.2 * kDeg}) {
      const Case c = make_case(rz(0.9) * ry(M_PI / 2 + off) * rz(M_PI / 4) * ry(-pitch), pitch, 3 * kDeg, 1.1);
      const DriftResult r = corrector.update(Quaterniond(c.r_ws), Quaterniond(c.r_w1f));
      ASSERT_NE(r.status, DriftStatus::kSingular);
      EXPECT_TRUE(r.solutions[0].within_limits && r.solutions[1].within_limits)
          << pitch << " " << off << ": " << r.solutions[0].pitch_rad << "/" << r.solutions[0].roll_rad << " "
          << r.solutions[1].pitch_rad << "/" << r.solutions[1].roll_rad;
      EXPECT_EQ(r.status, DriftStatus::kAmbiguous);
      EXPECT_NEAR(r.yaw_drift_rad, -0.3, 1e-12) << "previous drift held";
    }
  }
}

TEST(DriftCorrection, NoSolutionWithinLimitsIsReported) {
  DriftCorrector corrector;
  const Case c = make_case(ry(0.1), 40 * kDeg, 0.0, 0.2);  // pitch beyond the ROM
  const DriftResult r = corrector.update(Quaterniond(c.r_ws), Quaterniond(c.r_w1f));
  EXPECT_EQ(r.status, DriftStatus::kNoneWithinLimits);
  EXPECT_EQ(r.yaw_drift_rad, 0.0);
}

TEST(SurfaceFrame, OrthonormalWithHeadingAlongTorso) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const Matrix3d r_wb = rz(std::uniform_real_distribution<double>(-M_PI, M_PI)(rng)) * ry(0.2 * std::sin(i));
    const Vector3d n = (Vector3d::UnitZ() + 0.6 * Vector3d::Random()).normalized();
    const SurfaceFrame f = surface_frame(n, r_wb);
    Matrix3d basis;
    basis << f.t_h, f.t_l, f.n;
    EXPECT_LT((basis.transpose() * basis - Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(basis.determinant(), 1.0, 1e-12);
    EXPECT_NEAR(f.n.dot(n), 1.0, 1e-12);
    // t_h lies in span(heading, n) and points forward.
    EXPECT_NEAR(f.t_h.dot(n.cross(r_wb.col(0))), 0.0, 1e-12);
    EXPECT_GT(f.t_h.dot(r_wb.col(0)), 0.0);
  }
  // Flat ground, level torso: the basis is the torso's own x, y.
  const SurfaceFrame flat = surface_frame(Vector3d::UnitZ(), rz(0.5));
  EXPECT_LT((flat.t_h - rz(0.5).col(0)).norm(), 1e-12);
  EXPECT_LT((flat.t_l - rz(0.5).col(1)).norm(), 1e-12);
}

TEST(PlaneFit, RecoversPlaneThroughFourFeet) {
  const Vector3d n_true = Vector3d(0.2, -0.1, 1.0).normalized();
  Eigen::Matrix3Xd pts(3, 4);
  const Vector3d e1 = n_true.cross(Vector3d::UnitX()).normalized();
  const Vector3d e2 = n_true.cross(e1);
  const double xy[4][2] = {{0.45, 0.3}, {0.45, -0.3}, {-0.45, 0.3}, {-0.45, -0.3}};
  for (int i = 0; i < 4; ++i) pts.col(i) = Vector3d(0, 0, 0.1) + xy[i][0] * e1 + xy[i][1] * e2;
  PlaneFit fit;
  const PlaneFitResult r = fit.fit(pts);
  EXPECT_EQ(r.status, PlaneFitStatus::kFitted);
  EXPECT_NEAR(r.normal.dot(n_true), 1.0, 1e-12);
  EXPECT_GT(r.normal.z(), 0.0);
  EXPECT_NEAR(r.rms_residual_m, 0.0, 1e-9);
}

TEST(PlaneFit, NoisyPointsGiveLeastSquaresNormalAndResidual) {
  // V planks: feet at different heights; the best plane is tilted, residual nonzero.
  Eigen::Matrix3Xd pts(3, 4);
  pts << 0.45, 0.45, -0.45, -0.45,  //
      0.3, -0.3, 0.3, -0.3,         //
      0.02, -0.02, -0.02, 0.02;     // twisted: no plane fits exactly
  PlaneFit fit;
  const PlaneFitResult r = fit.fit(pts);
  EXPECT_EQ(r.status, PlaneFitStatus::kFitted);
  EXPECT_NEAR(r.normal.z(), 1.0, 1e-9);  // the symmetric twist averages to horizontal
  EXPECT_NEAR(r.rms_residual_m, 0.02, 1e-9);
}

TEST(PlaneFit, FallbackHoldsLastNormalForTooFewOrCollinearPoints) {
  PlaneFit fit;
  Eigen::Matrix3Xd two(3, 2);
  two << 0, 1, 0, 0, 0, 0.5;
  PlaneFitResult r = fit.fit(two);
  EXPECT_EQ(r.status, PlaneFitStatus::kHeldTooFewPoints);
  EXPECT_EQ(r.normal, Vector3d::UnitZ()) << "before any fit: world vertical";

  Eigen::Matrix3Xd three(3, 3);
  three << 0, 1, 0,  //
      0, 0, 1,       //
      0, 0.1, 0;     // tilted about y
  r = fit.fit(three);
  ASSERT_EQ(r.status, PlaneFitStatus::kFitted);
  const Vector3d tilted = r.normal;
  EXPECT_NEAR(tilted.dot(Vector3d(-0.1, 0, 1).normalized()), 1.0, 1e-12);

  r = fit.fit(two);
  EXPECT_EQ(r.status, PlaneFitStatus::kHeldTooFewPoints);
  EXPECT_EQ(r.normal, tilted);

  Eigen::Matrix3Xd line(3, 3);
  line << 0, 1, 2, 0, 1, 2, 0, 0, 0;
  r = fit.fit(line);
  EXPECT_EQ(r.status, PlaneFitStatus::kHeldDegenerate);
  EXPECT_EQ(r.normal, tilted);
}

// The stance normal filter: first sample as is, a step answered as a first-order lag of time
// constant tau (63 % after tau), a rocking sole's 10 Hz swing attenuated, reset = afresh.
Eigen::Vector3d tilted_about_x(double deg) {
  const double a = deg * M_PI / 180.0;
  return Eigen::Vector3d(0.0, -std::sin(a), std::cos(a));
}
double angle_deg(const Eigen::Vector3d &a, const Eigen::Vector3d &b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

TEST(StanceNormalFilter, FirstSampleThenFirstOrderLagOnTheSphere) {
  constexpr double kDt = 0.0025;
  StanceNormalFilter f(0.1);
  EXPECT_FALSE(f.initialised());
  EXPECT_LT(angle_deg(f.update(2.0 * tilted_about_x(30.0), kDt), tilted_about_x(30.0)), 1e-9);  // normalised
  EXPECT_TRUE(f.initialised());
  // A 10 deg step: after tau the filter has covered 1 - 1/e of it, after 5 tau all but 1 %.
  for (int k = 0; k < 40; ++k) f.update(tilted_about_x(40.0), kDt);
  EXPECT_NEAR(angle_deg(f.normal_w(), tilted_about_x(30.0)), 10.0 * (1.0 - std::exp(-1.0)), 0.15);
  for (int k = 0; k < 160; ++k) f.update(tilted_about_x(40.0), kDt);
  EXPECT_LT(angle_deg(f.normal_w(), tilted_about_x(40.0)), 0.1);
  EXPECT_NEAR(f.normal_w().norm(), 1.0, 1e-12);
  f.reset();
  EXPECT_LT(angle_deg(f.update(tilted_about_x(5.0), kDt), tilted_about_x(5.0)), 1e-9);
  f.update(Eigen::Vector3d::Zero(), kDt);  // no direction: ignored
  EXPECT_LT(angle_deg(f.normal_w(), tilted_about_x(5.0)), 1e-9);
}

TEST(StanceNormalFilter, RockingAttenuatedSlowTiltTrackedZeroPassesThrough) {
  constexpr double kDt = 0.0025;
  StanceNormalFilter f(0.1), raw(0.0);
  double swing_max = 0.0, lag_max = 0.0;
  for (int k = 0; k < 800; ++k) {  // 2 s: +-6 deg at 10 Hz about 15 deg, which tilts at 1 deg/s
    const double t = k * kDt, slow = 15.0 + t;
    const Eigen::Vector3d sensed = tilted_about_x(slow + 6.0 * std::sin(2.0 * M_PI * 10.0 * t));
    EXPECT_LT(angle_deg(raw.update(sensed, kDt), sensed), 1e-9);
    const Eigen::Vector3d n = f.update(sensed, kDt);
    if (t > 0.5) {
      swing_max = std::max(swing_max, angle_deg(n, tilted_about_x(slow)));
      lag_max = std::max(lag_max, std::abs(angle_deg(n, Eigen::Vector3d::UnitZ()) - slow));
    }
  }
  // Gain of a first order at 10 Hz with tau 0.1 s: 1/sqrt(1 + (2 pi 10 0.1)^2) = 0.16.
  EXPECT_LT(swing_max, 6.0 * 0.2);
  EXPECT_LT(lag_max, 6.0 * 0.2);  // the slow tilt's lag (0.1 deg) and what is left of the swing
  EXPECT_THROW(StanceNormalFilter(-0.1), std::invalid_argument);
  EXPECT_THROW(StanceNormalFilter(0.1, -0.1), std::invalid_argument);
}

TEST(StanceNormalFilter, SettlingSoleFollowedThenLowPassedFromWhereItSettled) {
  constexpr double kDt = 0.0025;
  StanceNormalFilter f(0.1, 0.05);
  // Touch-down: the sole turns from 20 deg onto the 5 deg surface over 40 ms, as sensed.
  for (int k = 0; k < 16; ++k) {
    const Eigen::Vector3d sensed = tilted_about_x(20.0 - 15.0 * k / 15.0);
    EXPECT_LT(angle_deg(f.update(sensed, kDt), sensed), 1e-9) << k;
  }
  for (int k = 16; k < 19; ++k) f.update(tilted_about_x(5.0), kDt);  // settled
  // The 20th sample (47.5 ms after the first) still passes through; the 21st (50 ms) is filtered.
  EXPECT_LT(angle_deg(f.update(tilted_about_x(7.0), kDt), tilted_about_x(7.0)), 1e-9);
  EXPECT_NEAR(angle_deg(f.update(tilted_about_x(17.0), kDt), tilted_about_x(7.0)), 10.0 * kDt / (0.1 + kDt), 0.01);
  f.reset();
  for (int k = 0; k < 24; ++k) f.update(tilted_about_x(5.0), kDt);  // a new stance, settled to 60 ms
  EXPECT_LT(angle_deg(f.normal_w(), tilted_about_x(5.0)), 1e-6);
  // From there on a low-pass: a 10 deg jump moves it by dt / (tau + dt) of the way.
  f.update(tilted_about_x(15.0), kDt);
  EXPECT_NEAR(angle_deg(f.normal_w(), tilted_about_x(5.0)), 10.0 * kDt / (0.1 + kDt), 0.01);
  // A new stance settles afresh.
  f.reset();
  EXPECT_LT(angle_deg(f.update(tilted_about_x(30.0), kDt), tilted_about_x(30.0)), 1e-9);
  EXPECT_LT(angle_deg(f.update(tilted_about_x(25.0), kDt), tilted_about_x(25.0)), 1e-9);
}

}  // namespace
}  // namespace sf::host
