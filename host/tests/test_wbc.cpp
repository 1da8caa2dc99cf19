// Task matrices of Table II, the WBC's physical consistency (EoM residual against RNEA,
// friction pyramid and torque limits), mode switching, swing tracking.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>
#include <vector>

#include "sf/host/wbc.h"

namespace sf::host {
namespace {

using Eigen::Vector3d;

RobotParams params() { return load_robot_params(default_robot_params_path(), default_share_dir()); }

// The V planks of the bench: two planks inclined towards each other about x (roll) at
// 30 / 19 deg (paper Sec. III-C). Left feet on the +30 deg plank, right feet on -19 deg.
std::array<Vector3d, kNumLegs> v_plank_normals() {
  const double l = 30.0 * M_PI / 180.0, r = 19.0 * M_PI / 180.0;
  const Vector3d left(0.0, -std::sin(l), std::cos(l));  // plank rising to the left
  const Vector3d right(0.0, std::sin(r), std::cos(r));
  return {left, right, left, right};
}

// Every foot reports its plank's normal (as the feet do standing on the V planks).
ContactInput sensed_v_plank_normals() {
  ContactInput ci;
  const auto normals = v_plank_normals();
  for (int i = 0; i < kNumLegs; ++i) {
    ci.sensed_normal_w[i] = normals[i];
    ci.sensed_normal_valid[i] = true;
  }
  return ci;
}

std::array<SurfaceFrame, kNumLegs> v_plank_frames() {
  std::array<SurfaceFrame, kNumLegs> frames;
  const auto normals = v_plank_normals();
  for (int i = 0; i < kNumLegs; ++i) frames[i] = surface_frame(normals[i], Eigen::Matrix3d::Identity());
  return frames;
}

// Signed distance of p to the boundary of triangle (a, b, c) in the xy plane (> 0 inside).
double triangle_margin(const Vector3d &p, const Vector3d &a, const Vector3d &b, const Vector3d &c) {
  auto edge = [&](const Vector3d &u, const Vector3d &w, const Vector3d &other) {
    const Eigen::Vector2d d = (w - u).head<2>().normalized();
    const Eigen::Vector2d nrm(-d.y(), d.x());
    const double side = nrm.dot((other - u).head<2>()) > 0 ? 1.0 : -1.0;
    return side * nrm.dot((p - u).head<2>());
  };
  return std::min({edge(a, b, c), edge(b, c, a), edge(c, a, b)});
}

// Friction pyramid with mu = 0.5 on the normals in use, lambda_min = 5 N, 80 Nm torque limits
// (met to torque_tol_nm).
void expect_within_pyramids_and_torque_limits(const WbcOutput &out, double torque_tol_nm) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vector3d l = out.x.segment<3>(lambda_index(leg));
    const SurfaceFrame &f = out.frames[leg];
    const double fn = f.n.dot(l);
    EXPECT_GE(fn, 5.0 - 1e-7);
    EXPECT_LE(std::abs(f.t_h.dot(l)), 0.5 * fn + 1e-7);
    EXPECT_LE(std::abs(f.t_l.dot(l)), 0.5 * fn + 1e-7);
  }
  for (double t : out.torque_nm) EXPECT_LE(std::abs(t), 80.0 + torque_tol_nm);
}

struct Fixture : ::testing::Test {
  Fixture() : model(params()) {}
  void standing(VectorQ &q, VectorV &v) {
    q = model.standing_configuration(0.6, -1.2);
    v.setZero();
  }
  WbcReference hold_reference(const VectorQ &q) {
    model.update(q, VectorV::Zero());
    WbcReference ref;
    ref.com_pos_w = model.com_w();
    ref.base_quat_wb = Eigen::Quaterniond(model.r_wb());
    for (int leg = 0; leg < kNumLegs; ++leg) ref.foot_pos_w[leg] = model.leg(leg).ankle_pos_w;
    return ref;
  }
  // Standing still on LF, RF, LH (RH swings) needs the CoM inside their triangle: the body
  // shifted towards LF by moving every leg's HAA/HFE (deterministic search over a small grid).
  VectorQ tripod_lf_rf_lh() {
    VectorQ q = model.standing_configuration(0.6, -1.2);
    double best = -1.0;
    VectorQ best_q = q;
    for (double dhaa : {-0.3, -0.15, 0.0, 0.15, 0.3}) {
      for (double dhfe : {-0.4, -0.2, 0.0, 0.2, 0.4}) {
        VectorQ qq = q;
        for (int leg = 0; leg < kNumLegs; ++leg) {
          qq(model.joint_v_index(leg, 0) + 1) += dhaa;
          qq(model.joint_v_index(leg, 1) + 1) += dhfe;
        }
        model.update(qq, VectorV::Zero());
        const double margin = triangle_margin(model.com_w(), model.leg(0).ankle_pos_w, model.leg(1).ankle_pos_w,
                                              model.leg(2).ankle_pos_w);
        if (margin > best) {
          best = margin;
          best_q = qq;
        }
      }
    }
    EXPECT_GT(best, 0.03) << "no configuration with the CoM 3 cm inside the support triangle";
    return best_q;
  }
  static ContactInput rh_swinging() {
    ContactInput ci;
    ci.in_contact = {true, true, true, false};
    return ci;
  }
  // The equations of motion with the solution's accelerations, forces and torques, against
  // RNEA (N, Nm per generalised coordinate).
  VectorV eom_residual(const VectorQ &q, const VectorV &v, const WbcOutput &out) {
    model.update(q, v);
    VectorV gen_force = VectorV::Zero();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      gen_force += model.leg(leg).jac_w.transpose() * out.x.segment<3>(lambda_index(leg));
      for (int j = 0; j < kJointsPerLeg; ++j) gen_force(model.joint_v_index(leg, j)) += out.torque_nm[leg * 3 + j];
    }
    return model.rnea(q, v, out.x.head<kNv>()) - gen_force;
  }
  // One tick of a fresh WBC with settings s; `report` gets the strict HQP's level `level`.
  WbcOutput solve_once(const WbcSettings &s, const VectorQ &q, const VectorV &v, const ContactInput &ci,
                       const WbcReference &ref, int level, HqpLevelReport &report) {
    WholeBodyController wbc(model, s);
    WbcOutput out;
    EXPECT_TRUE(wbc.update(q, v, ci, ref, out));
    report = wbc.hqp().report(level);
    return out;
  }
  // Holding still in q, RH asked to accelerate upwards.
  WbcReference rh_lifting(const VectorQ &q, double acc_up_mps2) {
    WbcReference ref = hold_reference(q);
    ref.foot_acc_w[3] = Vector3d(0.0, 0.0, acc_up_mps2);
    return ref;
  }
  RobotModel model;
};

TEST_F(Fixture, ModelMatchesTheUrdfPlusFeet) {
  EXPECT_NEAR(model.total_mass_kg(), 52.1 + 4 * 0.314, 0.1);
  // M symmetric positive definite; CRBA/NLE agree with RNEA.
  VectorQ q;
  VectorV v;
  standing(q, v);
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < kNv; ++i) v(i) = 0.5 * g(rng);
  VectorV a;
  for (int i = 0; i < kNv; ++i) a(i) = g(rng);
  model.update(q, v);
  const MatrixV mm = model.mass_matrix();
  EXPECT_LT((mm - mm.transpose()).norm(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixV>(mm).eigenvalues().minCoeff(), 0.0);
  const VectorV lhs = mm * a + model.nonlinear_effects();
  EXPECT_LT((lhs - model.rnea(q, v, a)).norm(), 1e-9);
}

TEST_F(Fixture, FrictionPyramidRowsAreEq7To9) {
  ContactMask c{true, false, true, true};
  const std::array<SurfaceFrame, kNumLegs> frames = v_plank_frames();
  HqpTask t;
  TaskWriter w(t, 0, 15);
  friction_pyramid(c, frames, 0.5, 5.0, w);
  EXPECT_TRUE(w.complete());
  // Rows of leg LF (first block): (+-t_h - mu n), (+-t_l - mu n), -n on lambda_LF only.
  const SurfaceFrame &f = frames[0];
  EXPECT_LT((t.d.block(0, lambda_index(0), 1, 3).transpose() - (f.t_h - 0.5 * f.n)).norm(), 1e-15);
  EXPECT_LT((t.d.block(1, lambda_index(0), 1, 3).transpose() - (-f.t_h - 0.5 * f.n)).norm(), 1e-15);
  EXPECT_LT((t.d.block(2, lambda_index(0), 1, 3).transpose() - (f.t_l - 0.5 * f.n)).norm(), 1e-15);
  EXPECT_LT((t.d.block(3, lambda_index(0), 1, 3).transpose() - (-f.t_l - 0.5 * f.n)).norm(), 1e-15);
  EXPECT_LT((t.d.block(4, lambda_index(0), 1, 3).transpose() + f.n).norm(), 1e-15);
  EXPECT_EQ(t.f(4), -5.0);
  EXPECT_EQ(t.d.block(0, 0, 5, lambda_index(0)).norm(), 0.0);
  // A force along n of 10 N satisfies all rows; one with |t| > mu |n| violates one.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kNx);
  x.segment<3>(lambda_index(0)) = 10.0 * f.n;
  x.segment<3>(lambda_index(2)) = 10.0 * frames[2].n;
  x.segment<3>(lambda_index(3)) = 10.0 * frames[3].n;
  EXPECT_LE((t.d * x - t.f).maxCoeff(), 0.0);
  x.segment<3>(lambda_index(0)) += 5.1 * f.t_h;
  EXPECT_GT((t.d * x - t.f).maxCoeff(), 0.0);
}

TEST_F(Fixture, ContactForceTaskIsEq11) {
  ContactMask c{true, true, false, true};
  const std::array<SurfaceFrame, kNumLegs> frames = v_plank_frames();
  HqpTask t;
  TaskWriter w(t, 9, 0);
  contact_force_optimization(c, frames, 0.25, w);
  EXPECT_TRUE(w.complete());
  // ||A lambda||^2 equals eq. 10's objective for any lambda.
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0, 50);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kNx);
  for (int i = kNv; i < kNx; ++i) x(i) = g(rng);
  double eq10 = 0.0;
  for (int leg : {0, 1, 3}) {
    const Vector3d l = x.segment<3>(lambda_index(leg));
    const SurfaceFrame &f = frames[leg];
    eq10 += std::pow(f.t_h.dot(l), 2) + std::pow(f.t_l.dot(l), 2) + std::pow(0.25 * f.n.dot(l), 2);
  }
  EXPECT_NEAR((t.a * x).squaredNorm(), eq10, 1e-9 * eq10);
  EXPECT_EQ(t.a.leftCols(kNv).norm(), 0.0);
}

TEST_F(Fixture, MotionTasksMatchModelJacobians) {
  VectorQ q;
  VectorV v;
  standing(q, v);
  v(0) = 0.3;
  v(4) = -0.2;
  v(8) = 1.0;
  model.update(q, v);
  HqpTask t;
  ContactMask c{true, true, true, false};
  TaskWriter w(t, 9, 0);
  com_motion(model, Vector3d(0, 0, 1), w);
  base_angular_motion(model, Vector3d(0.1, 0, 0), w);
  std::array<Vector3d, kNumLegs> acc{};
  acc[3] = Vector3d(0, 0, 2);
  swing_leg_motion(model, c, acc, 1.0, w);
  EXPECT_TRUE(w.complete());
  EXPECT_LT((t.a.block(0, 0, 3, kNv) - model.com_jacobian()).norm(), 1e-15);
  EXPECT_LT((t.b.head<3>() - (Vector3d(0, 0, 1) - model.com_drift_w())).norm(), 1e-15);
  EXPECT_LT((t.a.block(3, 3, 3, 3) - model.r_wb()).norm(), 1e-15);
  EXPECT_LT((t.a.block(6, 0, 3, kNv) - model.leg(3).jac_w).norm(), 1e-15);
  EXPECT_EQ(t.a.rightCols(kNx - kNv).norm(), 0.0);
  // The leg Jacobian is the ankle's: finite difference of its position along a joint.
  const int iv = model.joint_v_index(3, 1);
  VectorQ q2 = q;
  const double h = 1e-7;
  q2(iv + 1) += h;
  const Vector3d p0 = model.leg(3).ankle_pos_w;
  const Vector3d jcol = model.leg(3).jac_w.col(iv);
  model.update(q2, v);
  EXPECT_LT(((model.leg(3).ankle_pos_w - p0) / h - jcol).norm(), 1e-5);
}

class WbcOnPlanks : public Fixture, public ::testing::WithParamInterface<ControllerMode> {};

TEST_P(WbcOnPlanks, SolutionSatisfiesEomFrictionAndTorqueLimits) {
  VectorQ q;
  VectorV v;
  standing(q, v);
  WbcSettings s;
  s.mode = GetParam();
  WholeBodyController wbc(model, s);
  WbcReference ref = hold_reference(q);
  ref.com_pos_w.z() += 0.02;  // ask for some motion so the tasks are not trivially zero
  ContactInput ci = sensed_v_plank_normals();
  WbcOutput out;
  ASSERT_TRUE(wbc.update(q, v, ci, ref, out));
  const VectorV qdd = out.x.head<kNv>();
  EXPECT_FALSE(out.contact_motion_relaxed);  // priority 0 met exactly: Table II as written
  const VectorV residual = eom_residual(q, v, out);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9) << residual.transpose();
  // Contacts do not move (the model at (q, v) from eom_residual).
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LT((model.leg(leg).jac_w * qdd + model.leg(leg).drift_w).norm(), 1e-9);
  }
  expect_within_pyramids_and_torque_limits(out, 1e-7);
  // Newton for the whole robot: sum of contact forces = m (a_com - g).
  Vector3d total = Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) total += out.x.segment<3>(lambda_index(leg));
  const Vector3d a_com = model.com_jacobian() * qdd + model.com_drift_w();
  EXPECT_LT((total - model.total_mass_kg() * (a_com + Vector3d(0, 0, 9.80665))).norm(), 1e-6);
  // Priority 1 is met exactly (the hierarchy leaves room for it in full stance).
  EXPECT_LT(wbc.hqp().report(1).eq_residual_sq, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Modes, WbcOnPlanks,
                         ::testing::Values(ControllerMode::kStandard, ControllerMode::kTerrainAware));

TEST_F(Fixture, TerrainAwareAlignsForcesWithNormals) {
  VectorQ q;
  VectorV v;
  standing(q, v);
  const WbcReference ref = hold_reference(q);
  ContactInput ci = sensed_v_plank_normals();
  auto tangential_ratio = [&](ControllerMode mode, double gamma) {
    WbcSettings s;
    s.mode = mode;
    s.gamma = gamma;
    WholeBodyController wbc(model, s);
    WbcOutput out;
    EXPECT_TRUE(wbc.update(q, v, ci, ref, out));
    double ratio = 0.0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vector3d l = out.x.segment<3>(lambda_index(leg));
      const Vector3d n = ci.sensed_normal_w[leg];  // the true plank normal
      ratio += (l - n.dot(l) * n).norm() / n.dot(l) / kNumLegs;
    }
    return ratio;
  };
  const double standard = tangential_ratio(ControllerMode::kStandard, 0.25);
  const double aware = tangential_ratio(ControllerMode::kTerrainAware, 0.25);
  const double aware_small_gamma = tangential_ratio(ControllerMode::kTerrainAware, 0.1);
  // Paper Fig. 10/11: tangential/normal force ratio drops with the terrain-aware controller
  // and with a smaller gamma.
  EXPECT_LT(aware, 0.6 * standard);
  EXPECT_LT(aware_small_gamma, aware);
}

TEST_F(Fixture, SwingLegTracksItsAccelerationAndCarriesNoForce) {
  const VectorQ q = tripod_lf_rf_lh();
  const VectorV v = VectorV::Zero();
  const ContactInput ci = rh_swinging();
  const WbcReference ref = rh_lifting(q, 3.0);
  WbcSettings s;
  WholeBodyController wbc(model, s);
  WbcOutput out;
  ASSERT_TRUE(wbc.update(q, v, ci, ref, out));
  EXPECT_LT(out.x.segment<3>(lambda_index(3)).norm(), 1e-9);
  EXPECT_LT(wbc.hqp().report(1).eq_residual_sq, 1e-12);
  model.update(q, v);
  const Vector3d acc = model.leg(3).jac_w * out.x.head<kNv>() + model.leg(3).drift_w;
  EXPECT_LT((acc - Vector3d(0, 0, 3.0)).norm(), 1e-6);
  // The other tasks of priority 1 hold too: CoM and base still.
  EXPECT_LT((model.com_jacobian() * out.x.head<kNv>() + model.com_drift_w()).norm(), 1e-6);
}

TEST_F(Fixture, AnUnreachableSwingGivesWayBeforeTheBase) {
  // RH asked for 300 m/s^2 upwards, past what its drives can give: priority 1 cannot meet
  // every task, and the swing weight decides which gives way (see WbcSettings::swing_weight).
  const VectorQ q = tripod_lf_rf_lh();
  const VectorV v = VectorV::Zero();
  const ContactInput ci = rh_swinging();
  const WbcReference ref = rh_lifting(q, 300.0);
  // The base's share of the level's squared error (CoM m/s^2, base rad/s^2, as the level
  // weighs them) and the swing foot's acceleration error (m/s^2).
  const auto errors = [&](double weight) {
    WbcSettings s;
    s.swing_weight = weight;
    HqpLevelReport priority1;
    const WbcOutput out = solve_once(s, q, v, ci, ref, 1, priority1);
    EXPECT_GT(priority1.eq_residual_sq, 1.0);  // not met
    model.update(q, v);
    const Eigen::VectorXd qdd = out.x.head<kNv>();
    const Vector3d com_acc = model.com_jacobian() * qdd + model.com_drift_w();
    const Vector3d base_angacc = model.r_wb() * qdd.segment<3>(3);
    const Vector3d foot_acc = model.leg(3).jac_w * qdd + model.leg(3).drift_w;
    return std::make_pair(com_acc.squaredNorm() + base_angacc.squaredNorm(), (foot_acc - ref.foot_acc_w[3]).norm());
  };
  const auto [base_err_full, foot_err_full] = errors(1.0);
  const auto [base_err_low, foot_err_low] = errors(0.3);
  EXPECT_LT(base_err_low, 0.25 * base_err_full);  // measured: 45 against 497
  EXPECT_GT(foot_err_low, foot_err_full);         // 74 against 66 m/s^2
}

TEST_F(Fixture, FeetThatCannotBeStoppedGiveWayNotTheDynamics) {
  // The whole robot sliding at 1.5 m/s with every foot's contact damping at 400 /s: the
  // no-motion rows ask 600 m/s^2 of each foot, past what friction and the drives allow, so
  // Table II's priority 0 has no exact solution.
  VectorQ q;
  VectorV v;
  standing(q, v);
  v(0) = 1.5;
  const WbcReference ref = hold_reference(q);
  ContactInput ci;
  ci.contact_damping_per_s = per_leg(400.0);
  const auto solve = [&](bool relax) {
    WbcSettings s;
    s.relax_contact_motion = relax;
    HqpLevelReport priority0;
    const WbcOutput out = solve_once(s, q, v, ci, ref, 0, priority0);
    EXPECT_EQ(priority0.phase, HqpPhase::kSlack);  // of the strict problem, solved either way
    return out;
  };
  const WbcOutput strict = solve(false);
  EXPECT_FALSE(strict.contact_motion_relaxed);
  EXPECT_GT(eom_residual(q, v, strict).cwiseAbs().maxCoeff(), 1.0);  // the slack went into the dynamics
  const WbcOutput relaxed = solve(true);
  EXPECT_TRUE(relaxed.contact_motion_relaxed);
  EXPECT_GT(relaxed.contact_motion_residual_sq, 1.0);  // the feet's wish is what gave way
  EXPECT_LT(eom_residual(q, v, relaxed).cwiseAbs().maxCoeff(), 1e-8);
  // 1e-6 Nm: an active torque limit is met to the QP's rounding (measured 1.7e-7).
  expect_within_pyramids_and_torque_limits(relaxed, 1e-6);
}

TEST(ContactRelaxation, PriorityZeroSplitsIntoHardRowsAndTheStanceFeetsMotion) {
  // Priority 0 as the WBC writes it: EoM, then 3 rows per leg, then the inequalities; each row
  // tagged with its index. RF swings: its lambda = 0 rows stay hard with the EoM.
  HqpTask p0, hard, motion;
  p0.set_rows(kEomRows + 3 * kNumLegs, 10, kNx);
  for (int r = 0; r < p0.eq_rows(); ++r) {
    p0.a(r, 0) = r;
    p0.b(r) = -r;
  }
  p0.d.setRandom();
  p0.f.setRandom();
  ASSERT_TRUE(split_contact_rows(p0, ContactMask{true, false, true, true}, hard, motion));
  const std::vector<int> hard_rows{0, 1, 2, 3, 4, 5, 9, 10, 11};
  const std::vector<int> motion_rows{6, 7, 8, 12, 13, 14, 15, 16, 17};
  ASSERT_EQ(hard.eq_rows(), 9);
  ASSERT_EQ(motion.eq_rows(), 9);
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(hard.a(k, 0), hard_rows[static_cast<size_t>(k)]);
    EXPECT_EQ(hard.b(k), -hard_rows[static_cast<size_t>(k)]);
    EXPECT_EQ(motion.a(k, 0), motion_rows[static_cast<size_t>(k)]);
  }
  EXPECT_EQ(motion.ineq_rows(), 0);
  EXPECT_EQ(hard.d, p0.d);
  EXPECT_EQ(hard.f, p0.f);
  // Not that layout: nothing split.
  p0.set_rows(kEomRows + 3, 0, kNx);
  EXPECT_FALSE(split_contact_rows(p0, ContactMask{true, true, true, true}, hard, motion));
}

TEST_F(Fixture, ModeSwitchAtRunTimeChangesNormalsAndGamma) {
  VectorQ q;
  VectorV v;
  standing(q, v);
  const WbcReference ref = hold_reference(q);
  ContactInput ci = sensed_v_plank_normals();
  WbcSettings s;
  s.mode = ControllerMode::kStandard;
  WholeBodyController wbc(model, s);
  WbcOutput out;
  ASSERT_TRUE(wbc.update(q, v, ci, ref, out));
  EXPECT_EQ(out.gamma, 1.0);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_LT((out.frames[leg].n - out.plane_normal_w).norm(), 1e-12);
  wbc.set_mode(ControllerMode::kTerrainAware);
  ASSERT_TRUE(wbc.update(q, v, ci, ref, out));
  EXPECT_EQ(out.gamma, 0.25);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_LT((out.frames[leg].n - ci.sensed_normal_w[leg]).norm(), 1e-12);
}

}  // namespace
}  // namespace sf::host
