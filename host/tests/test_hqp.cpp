// The strict hierarchical QP against an independent reference: every level solved directly
// in x with proxsuite, the levels above imposed as explicit constraints (A_j x = A_j x*_j,
// D_j x <= f_j + w*_j) instead of null-space projection. Level objectives
// ||A_p x - b_p||^2 + ||w_p||^2 are unique, so they must agree.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cstdio>
#include <algorithm>
#include <limits>
#include <proxsuite/proxqp/dense/dense.hpp>
#include <random>
#include <vector>

#include "sf/host/hqp.h"
#include "sf/host/qp_backend.h"

namespace sf::host {
namespace {

namespace pq = proxsuite::proxqp;
using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Level {
  MatrixXd a, d;
  VectorXd b, f;
};

std::vector<Level> random_hierarchy(std::mt19937 &rng, int n, int n_levels) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_int_distribution<int> eq_rows(0, n / 2), in_rows(0, 8);
  std::vector<Level> h;
  for (int p = 0; p < n_levels; ++p) {
    Level l;
    const int me = eq_rows(rng), mi = in_rows(rng);
    l.a = MatrixXd::NullaryExpr(me, n, [&] { return g(rng); });
    if (me >= 2 && p % 2 == 1) l.a.row(me - 1) = 2.0 * l.a.row(0);  // rank deficient
    l.b = VectorXd::NullaryExpr(me, [&] { return g(rng); });
    l.d = MatrixXd::NullaryExpr(mi, n, [&] { return g(rng); });
    l.f = VectorXd::NullaryExpr(mi, [&] { return 0.5 * g(rng); });
    h.push_back(l);
  }
  return h;
}

// Reference: returns the per-level objective values.
std::vector<double> reference_solve(const std::vector<Level> &h, int n) {
  std::vector<double> objectives;
  MatrixXd eq_a(0, n);
  VectorXd eq_b(0);
  MatrixXd in_d(0, n);
  VectorXd in_f(0);
  for (const Level &l : h) {
    const int mi = static_cast<int>(l.d.rows());
    const int nv = n + mi;
    MatrixXd hess = MatrixXd::Zero(nv, nv);
    hess.topLeftCorner(n, n) = 2.0 * l.a.transpose() * l.a;
    hess.bottomRightCorner(mi, mi) = 2.0 * MatrixXd::Identity(mi, mi);
    VectorXd grad = VectorXd::Zero(nv);
    grad.head(n) = -2.0 * l.a.transpose() * l.b;
    MatrixXd ae = MatrixXd::Zero(eq_a.rows(), nv);
    ae.leftCols(n) = eq_a;
    const int n_in = static_cast<int>(in_d.rows()) + mi;
    MatrixXd c = MatrixXd::Zero(n_in, nv);
    VectorXd u(n_in), lo = VectorXd::Constant(n_in, -std::numeric_limits<double>::infinity());
    c.topLeftCorner(in_d.rows(), n) = in_d;
    u.head(in_d.rows()) = in_f;
    c.bottomLeftCorner(mi, n) = l.d;
    c.bottomRightCorner(mi, mi) = -MatrixXd::Identity(mi, mi);
    u.tail(mi) = l.f;
    if (eq_a.rows() == n) {
      // The levels above pin x completely: nothing to optimise, the slack is what is left.
      const VectorXd x = eq_a.transpose() * eq_b;  // eq_a is orthonormal and square here
      const VectorXd w = (l.d * x - l.f).cwiseMax(0.0);
      objectives.push_back((l.a * x - l.b).squaredNorm() + w.squaredNorm());
      MatrixXd id(in_d.rows() + mi, n);
      id << in_d, l.d;
      VectorXd iff(in_f.size() + mi);
      iff << in_f, l.f + w + VectorXd::Constant(mi, 1e-9);
      in_d = id;
      in_f = iff;
      continue;
    }
    pq::dense::QP<double> qp(nv, static_cast<int>(ae.rows()), n_in);
    qp.settings.eps_abs = 1e-9;
    qp.settings.eps_primal_inf = 1e-14;
    qp.settings.eps_dual_inf = 1e-14;
    qp.settings.eps_rel = 0.0;
    qp.settings.max_iter = 100000;
    qp.init(hess, grad, ae, eq_b, c, lo, u);
    qp.solve();
    // A few deep levels end at the iteration cap a hair short of 1e-9; their objective is
    // still compared (and agrees), so only a real failure status is an error here.
    EXPECT_TRUE(qp.results.info.status == pq::QPSolverOutput::PROXQP_SOLVED ||
                qp.results.info.status == pq::QPSolverOutput::PROXQP_MAX_ITER_REACHED)
        << "reference level " << objectives.size();
    const VectorXd x = qp.results.x.head(n);
    const VectorXd w = qp.results.x.tail(mi);
    objectives.push_back((l.a * x - l.b).squaredNorm() + w.squaredNorm());
    // Optimal set of this level, as constraints for the levels below. The stacked equality
    // rows are reduced to an orthonormal basis of their row space (SVD), so the reference
    // solver never sees redundant equalities.
    MatrixXd ea(eq_a.rows() + l.a.rows(), n);
    ea << eq_a, l.a;
    if (ea.rows() > 0) {
      Eigen::JacobiSVD<MatrixXd> svd(ea, Eigen::ComputeFullV);
      const auto &sv = svd.singularValues();
      int rank = 0;
      while (rank < sv.size() && sv(rank) > 1e-9 * std::max(1.0, sv(0))) ++rank;
      eq_a = svd.matrixV().leftCols(rank).transpose();
      eq_b = eq_a * x;
    }
    MatrixXd id(in_d.rows() + mi, n);
    id << in_d, l.d;
    VectorXd iff(in_f.size() + mi);
    // A 1e-9 margin keeps the reference's later QPs strictly feasible (its solver declares
    // "primal infeasible" on constraints that are active to the last bit).
    iff << in_f, l.f + w.cwiseMax(0.0) + VectorXd::Constant(mi, 1e-9);
    in_d = id;
    in_f = iff;
  }
  return objectives;
}

void load(HierarchicalQp &hqp, const std::vector<Level> &h, int n) {
  for (size_t p = 0; p < h.size(); ++p) {
    HqpTask &t = hqp.task(static_cast<int>(p));
    t.set_rows(static_cast<int>(h[p].a.rows()), static_cast<int>(h[p].d.rows()), n);
    t.a = h[p].a;
    t.b = h[p].b;
    t.d = h[p].d;
    t.f = h[p].f;
  }
}

double level_objective(const HierarchicalQp &hqp, int p) {
  return hqp.report(p).eq_residual_sq + hqp.report(p).slack_sq;
}

std::vector<HqpLevelCapacity> capacities(int levels) {
  return std::vector<HqpLevelCapacity>(static_cast<size_t>(levels), {kHqpMaxRows, 8});
}

TEST(Hqp, MatchesReferenceOnRandomHierarchies) {
  std::mt19937 rng(42);
  int slack_levels = 0, exact_levels = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 6 + trial % 20;
    const int n_levels = 3 + trial % 2;
    const auto h = random_hierarchy(rng, n, n_levels);
    HierarchicalQp hqp(n, capacities(n_levels));
    load(hqp, h, n);
    ASSERT_TRUE(hqp.solve()) << "trial " << trial << " n " << n << " status " << int(hqp.report(0).qp_status)
                             << int(hqp.report(1).qp_status) << int(hqp.report(2).qp_status) << " ranks "
                             << hqp.report(0).rank << hqp.report(1).rank << hqp.report(2).rank << " it "
                             << hqp.report(0).qp_iterations << " " << hqp.report(1).qp_iterations << " "
                             << hqp.report(2).qp_iterations;
    const std::vector<double> ref = reference_solve(h, n);
    for (int p = 0; p < n_levels; ++p) {
      EXPECT_NEAR(level_objective(hqp, p), ref[static_cast<size_t>(p)], 1e-6 * (1.0 + ref[static_cast<size_t>(p)]))
          << "trial " << trial << " level " << p;
      (hqp.report(p).phase == HqpPhase::kSlack ? slack_levels : exact_levels)++;
    }
    // Every inequality holds with the slack its level settled for.
    for (int p = 0; p < n_levels; ++p) {
      const Level &l = h[static_cast<size_t>(p)];
      if (l.d.rows() == 0) continue;
      const VectorXd viol = l.d * hqp.x() - l.f - hqp.slack(p).head(l.d.rows());
      EXPECT_LT(viol.maxCoeff(), 1e-7) << "trial " << trial << " level " << p;
    }
  }
  // Both code paths were exercised.
  EXPECT_GT(slack_levels, 10);
  EXPECT_GT(exact_levels, 10);
}

TEST(Hqp, AddingLowerLevelsNeverWorsensHigherOnes) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 10 + trial % 15;
    const auto h = random_hierarchy(rng, n, 4);
    HierarchicalQp hqp(n, capacities(4));
    load(hqp, h, n);
    std::vector<std::vector<double>> obj(4);
    for (int k = 1; k <= 4; ++k) {
      ASSERT_TRUE(hqp.solve_levels(k));
      for (int p = 0; p < k; ++p) obj[static_cast<size_t>(k - 1)].push_back(level_objective(hqp, p));
    }
    for (int k = 1; k < 4; ++k) {
      for (int p = 0; p < k; ++p) {
        const double before = obj[static_cast<size_t>(k - 1)][static_cast<size_t>(p)];
        const double after = obj[3][static_cast<size_t>(p)];
        EXPECT_NEAR(after, before, 1e-7 * (1.0 + before)) << "trial " << trial << " level " << p;
      }
    }
  }
}

TEST(Hqp, EqualityOnlyHierarchyIsExactNullSpaceProjection) {
  // Two consistent levels: x must satisfy both exactly; the first level wins a conflict.
  const int n = 3;
  HierarchicalQp hqp(n, {{1, 0}, {2, 0}});
  HqpTask &t0 = hqp.task(0);
  t0.set_rows(1, 0, n);
  t0.a << 1, 0, 0;
  t0.b << 2;
  HqpTask &t1 = hqp.task(1);
  t1.set_rows(2, 0, n);
  t1.a << 1, 0, 0,  //
      0, 1, 0;
  t1.b << 5, 3;  // x0 = 5 conflicts with level 0
  ASSERT_TRUE(hqp.solve());
  EXPECT_NEAR(hqp.x()(0), 2.0, 1e-12);
  EXPECT_NEAR(hqp.x()(1), 3.0, 1e-12);
  EXPECT_NEAR(hqp.x()(2), 0.0, 1e-12);  // min-norm in the unconstrained direction
  EXPECT_NEAR(hqp.report(1).eq_residual_sq, 9.0, 1e-12);
}

TEST(Hqp, InfeasibleInequalitiesKeepTheirSlackBelow) {
  // Level 0: x0 <= -1 and -x0 <= -1 (x0 >= 1): slack 1 split evenly (w = 1, 1 minimises
  // w1^2 + w2^2 with w1 + w2 = 2). Level 1 asks x0 = 10: it must not re-open the slacks.
  HierarchicalQp hqp(2, {{0, 2}, {1, 0}});
  HqpTask &t0 = hqp.task(0);
  t0.set_rows(0, 2, 2);
  t0.d << 1, 0, -1, 0;
  t0.f << -1, -1;
  HqpTask &t1 = hqp.task(1);
  t1.set_rows(1, 0, 2);
  t1.a << 1, 0;
  t1.b << 10;
  ASSERT_TRUE(hqp.solve());
  EXPECT_EQ(hqp.report(0).phase, HqpPhase::kSlack);
  // Held constraints get a 1e-9 (1 + |f|) round-off allowance: x0 may move that far.
  EXPECT_NEAR(hqp.x()(0), 0.0, 1e-8);
  EXPECT_NEAR(hqp.slack(0)(0), 1.0, 1e-9);
  EXPECT_NEAR(hqp.slack(0)(1), 1.0, 1e-9);
  EXPECT_NEAR(hqp.report(1).eq_residual_sq, 100.0, 1e-6);
}

TEST(Hqp, ProxsuiteBackendAgreesWithEiquadprog) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 4; ++trial) {
    const int n = 8 + 3 * trial;
    const auto h = random_hierarchy(rng, n, 3);
    HierarchicalQp a(n, capacities(3), QpSolverKind::kEiquadprog);
    HierarchicalQp b(n, capacities(3), QpSolverKind::kProxsuite);
    load(a, h, n);
    load(b, h, n);
    ASSERT_TRUE(a.solve());
    ASSERT_TRUE(b.solve());
    for (int p = 0; p < 3; ++p) {
      EXPECT_NEAR(level_objective(a, p), level_objective(b, p), 1e-5 * (1 + level_objective(a, p)))
          << trial << " " << p;
    }
  }
}

// A slack-phase QP captured from footd on the V planks (level 1, four contacts: M'M of rank
// 6 of 12, largest eigenvalue 0.11; the file holds H with the former absolute 1e-12 ridge).
// With that ridge eiquadprog never returned and the daemon hung in its tick; with the ridge
// relative to the Hessian's scale it solves in a few iterations.
TEST(Hqp, SlackPhaseRidgeKeepsARankDeficientSmallScaleLevelSolvable) {
  std::FILE *f = std::fopen(SF_HOST_TEST_DATA "/hqp_hung_slack_phase.bin", "rb");
  ASSERT_NE(f, nullptr);
  long n = 0, m = 0;
  ASSERT_EQ(std::fread(&n, sizeof n, 1, f), 1u);
  ASSERT_EQ(std::fread(&m, sizeof m, 1, f), 1u);
  ASSERT_EQ(n, 12);
  MatrixXd h(n, n), c(m, n);
  VectorXd g(n), cv(m), y(n);
  ASSERT_EQ(std::fread(h.data(), sizeof(double), static_cast<size_t>(n * n), f), static_cast<size_t>(n * n));
  ASSERT_EQ(std::fread(g.data(), sizeof(double), static_cast<size_t>(n), f), static_cast<size_t>(n));
  ASSERT_EQ(std::fread(c.data(), sizeof(double), static_cast<size_t>(m * n), f), static_cast<size_t>(m * n));
  ASSERT_EQ(std::fread(cv.data(), sizeof(double), static_cast<size_t>(m), f), static_cast<size_t>(m));
  std::fclose(f);
  h.diagonal().array() -= 1e-12;  // back to M'M
  Eigen::SelfAdjointEigenSolver<MatrixXd> eig(h);
  EXPECT_LT(eig.eigenvalues()(0), 1e-9);     // rank deficient...
  EXPECT_LT(eig.eigenvalues()(n - 1), 0.2);  // ... and small-scaled
  h.diagonal().array() += hqp_slack_ridge(h.diagonal().maxCoeff());
  auto qp = make_eiquadprog_backend(static_cast<int>(n), static_cast<int>(m));
  ASSERT_EQ(qp->solve(h, g, c, cv, y), QpStatus::kOptimal);
  EXPECT_LT(qp->last_iterations(), 100);
  EXPECT_GT((c * y + cv).minCoeff(), -1e-6);
  // The same optimum as a reference solver on M'M with no ridge at all.
  pq::dense::QP<double> ref(static_cast<int>(n), 0, static_cast<int>(m));
  ref.settings.eps_abs = 1e-10;
  h.diagonal().array() -= hqp_slack_ridge(h.diagonal().maxCoeff());
  ref.init(h, g, std::nullopt, std::nullopt, -c, std::nullopt, cv);
  ref.solve();
  const double obj = 0.5 * y.dot(h * y) + g.dot(y);
  const VectorXd &yr = ref.results.x;
  EXPECT_NEAR(obj, 0.5 * yr.dot(h * yr) + g.dot(yr), 1e-4 * std::abs(obj));
}

TEST(Hqp, RejectsBadDimensions) {
  EXPECT_THROW(HierarchicalQp(0, {{1, 1}}), std::invalid_argument);
  EXPECT_THROW(HierarchicalQp(kHqpMaxVars + 1, {{1, 1}}), std::invalid_argument);
  EXPECT_THROW(HierarchicalQp(4, {{kHqpMaxRows + 1, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace sf::host
