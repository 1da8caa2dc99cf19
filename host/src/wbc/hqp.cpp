#include "sf/host/hqp.h"

#include <Eigen/Householder>
#include <algorithm>
#include <cmath>
#include <Eigen/QR>
#include <stdexcept>
#include <string>

namespace sf::host {

using HqpMatrixT = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                 kHqpMaxVars, kHqpMaxRows>;

void HqpTask::set_rows(int eq_rows, int ineq_rows, int n_vars) {
  a.setZero(eq_rows, n_vars);
  b.setZero(eq_rows);
  d.setZero(ineq_rows, n_vars);
  f.setZero(ineq_rows);
}

struct HierarchicalQp::Level {
  explicit Level(int n_vars) : qr_t(n_vars, kHqpMaxRows), qr_b(kHqpMaxRows, n_vars) {}
  HqpLevelCapacity cap;
  int ineq_offset = 0;  // first row of this level's inequalities in the stacked constraints
  int ineq_total = 0;   // rows of all inequalities down to this level
  HqpTask task;
  HqpLevelReport report;
  Eigen::VectorXd slack;  // capacity rows; rows beyond the task's ineq_rows stay 0

  // Exact phase: y = z, H = I.
  std::unique_ptr<QpBackend> qp_a;
  Eigen::MatrixXd h_a, c_a;
  Eigen::VectorXd g_a, cv_a, y_a;
  // Slack phase: y = (z, w).
  std::unique_ptr<QpBackend> qp_b;
  Eigen::MatrixXd h_b, c_b;
  Eigen::VectorXd g_b, cv_b, y_b;

  Eigen::ColPivHouseholderQR<HqpMatrixT> qr_t;  // of (A N)': rank and row-space basis
  Eigen::HouseholderQR<HqpMatrix> qr_b;         // least squares in that basis
};

HierarchicalQp::HierarchicalQp(int n_vars, const std::vector<HqpLevelCapacity>& levels,
                               QpSolverKind solver)
    : n_(n_vars), x_(Eigen::VectorXd::Zero(n_vars)), x_p_(Eigen::VectorXd::Zero(n_vars)) {
  if (n_vars <= 0 || n_vars > kHqpMaxVars) {
    throw std::invalid_argument("HierarchicalQp: n_vars " + std::to_string(n_vars) +
                                " outside 1.." + std::to_string(kHqpMaxVars));
  }
  int offset = 0;
  for (const HqpLevelCapacity& cap : levels) {
    if (cap.eq_rows < 0 || cap.eq_rows > kHqpMaxRows || cap.ineq_rows < 0 ||
        cap.ineq_rows > kHqpMaxRows) {
      throw std::invalid_argument("HierarchicalQp: level capacity outside 0.." +
                                  std::to_string(kHqpMaxRows) + " rows");
    }
    auto l = std::make_unique<Level>(n_vars);
    l->cap = cap;
    l->ineq_offset = offset;
    offset += cap.ineq_rows;
    l->ineq_total = offset;
    l->task.set_rows(cap.eq_rows, cap.ineq_rows, n_vars);
    l->slack = Eigen::VectorXd::Zero(cap.ineq_rows);
    const int nb = n_vars + cap.ineq_rows;
    l->qp_a = make_qp_backend(solver, n_vars, offset);
    l->h_a = Eigen::MatrixXd::Identity(n_vars, n_vars);
    l->g_a = Eigen::VectorXd::Zero(n_vars);
    l->c_a = Eigen::MatrixXd::Zero(offset, n_vars);
    l->cv_a = Eigen::VectorXd::Zero(offset);
    l->y_a = Eigen::VectorXd::Zero(n_vars);
    l->qp_b = make_qp_backend(solver, nb, offset);
    l->h_b = Eigen::MatrixXd::Zero(nb, nb);
    l->g_b = Eigen::VectorXd::Zero(nb);
    l->c_b = Eigen::MatrixXd::Zero(offset, nb);
    l->cv_b = Eigen::VectorXd::Zero(offset);
    l->y_b = Eigen::VectorXd::Zero(nb);
    levels_.push_back(std::move(l));
  }
}

HierarchicalQp::~HierarchicalQp() = default;

HqpTask& HierarchicalQp::task(int level) { return levels_.at(static_cast<size_t>(level))->task; }
const HqpTask& HierarchicalQp::task(int level) const {
  return levels_.at(static_cast<size_t>(level))->task;
}
const HqpLevelReport& HierarchicalQp::report(int level) const {
  return levels_.at(static_cast<size_t>(level))->report;
}
const Eigen::VectorXd& HierarchicalQp::slack(int level) const {
  return levels_.at(static_cast<size_t>(level))->slack;
}

bool HierarchicalQp::solve() { return solve_levels(num_levels()); }

bool HierarchicalQp::solve_levels(int n_levels) {
  x_.setZero();
  null_.setIdentity(n_, n_);
  for (auto& l : levels_) {
    l->report = HqpLevelReport{};
    l->slack.setZero();
  }
  for (int p = 0; p < n_levels && p < num_levels(); ++p) {
    const HqpTask& t = levels_[static_cast<size_t>(p)]->task;
    if (t.eq_rows() > levels_[static_cast<size_t>(p)]->cap.eq_rows ||
        t.ineq_rows() > levels_[static_cast<size_t>(p)]->cap.ineq_rows || t.a.cols() != n_ ||
        t.d.cols() != n_) {
      return false;  // task resized beyond its capacity: a programming error upstream
    }
    if (!solve_level(p)) return false;
  }
  return true;
}

bool HierarchicalQp::solve_level(int p) {
  Level& lv = *levels_[static_cast<size_t>(p)];
  const HqpTask& t = lv.task;
  const int m_eq = t.eq_rows();
  const int m_in = t.ineq_rows();

  // Equality task restricted to the remaining space: M z = r with x = x* + N z.
  HqpMatrix m;
  m.noalias() = t.a * null_;
  HqpVector r = t.b;
  r.noalias() -= t.a * x_;

  // Row space of M (Q1, rank k) and its min-norm least-squares step z0 = Q1 y.
  HqpSquare q1q1t = HqpSquare::Zero(n_, n_);
  HqpVarVector z0 = HqpVarVector::Zero(n_);
  int k = 0;
  if (m_eq > 0) {
    lv.qr_t.compute(m.transpose());
    // Rank against an absolute scale (the task's own rows), not Eigen's default relative to
    // the largest pivot: once the space left is (numerically) empty, M = A N is all
    // round-off and must come out as rank 0.
    const double scale = std::max(1.0, t.a.rowwise().norm().maxCoeff());
    const auto r_diag = lv.qr_t.matrixQR().diagonal();
    while (k < r_diag.size() && std::abs(r_diag(k)) > rank_tol_ * scale) ++k;
    if (k > 0) {
      HqpSquare q(n_, n_);
      HqpVarVector work(n_);
      lv.qr_t.householderQ().evalTo(q, work);
      HqpMatrix bmat;
      bmat.noalias() = m * q.leftCols(k);
      lv.qr_b.compute(bmat);
      HqpVarVector y = lv.qr_b.solve(r);
      z0.noalias() = q.leftCols(k) * y;
      q1q1t.noalias() = q.leftCols(k) * q.leftCols(k).transpose();
    }
  }
  lv.report.rank = k;
  HqpSquare null_next = null_ - q1q1t;
  Eigen::VectorXd& x_p = x_p_;
  x_p = x_ + z0;

  // Phase A: x = x_p + N' z, min ||z||^2, every inequality hard (this level's without slack).
  for (int j = 0; j <= p; ++j) {
    const Level& lj = *levels_[static_cast<size_t>(j)];
    const int rows = lj.task.ineq_rows();
    auto c_blk = lv.c_a.block(lj.ineq_offset, 0, lj.cap.ineq_rows, n_);
    auto cv_blk = lv.cv_a.segment(lj.ineq_offset, lj.cap.ineq_rows);
    c_blk.setZero();
    cv_blk.setOnes();  // padding rows: 0 z + 1 >= 0, never active
    if (rows == 0) continue;
    c_blk.topRows(rows).noalias() = -lj.task.d * null_next;
    cv_blk.head(rows) = lj.task.f - lj.task.d * x_p;
    if (j < p) cv_blk.head(rows) += lj.slack.head(rows);
  }
  QpStatus st = lv.qp_a->solve(lv.h_a, lv.g_a, lv.c_a, lv.cv_a, lv.y_a, true);
  lv.report.qp_iterations = lv.qp_a->last_iterations();
  if (st == QpStatus::kOptimal) {
    x_ = x_p;
    x_.noalias() += null_next * lv.y_a;
    lv.report.phase = HqpPhase::kExact;
  } else {
    // Phase B: (z, w) with x = x* + N z:
    //   min ||M z - r||^2 + ||w||^2   s.t.  D_p x - f_p <= w,  D_j x <= f_j + w*_j (j < p).
    const int nb = n_ + lv.cap.ineq_rows;
    lv.h_b.setZero();
    lv.h_b.topLeftCorner(n_, n_).noalias() = m.transpose() * m;
    // eiquadprog needs H > 0: a relative ridge far below the solve tolerance.
    const double reg = 1e-12 * std::max(1.0, lv.h_b.diagonal().head(n_).maxCoeff());
    lv.h_b.topLeftCorner(n_, n_).diagonal().array() += reg;
    lv.h_b.bottomRightCorner(lv.cap.ineq_rows, lv.cap.ineq_rows).setIdentity();
    lv.g_b.setZero();
    lv.g_b.head(n_).noalias() = -m.transpose() * r;
    for (int j = 0; j <= p; ++j) {
      const Level& lj = *levels_[static_cast<size_t>(j)];
      const int rows = lj.task.ineq_rows();
      auto c_blk = lv.c_b.block(lj.ineq_offset, 0, lj.cap.ineq_rows, nb);
      auto cv_blk = lv.cv_b.segment(lj.ineq_offset, lj.cap.ineq_rows);
      c_blk.setZero();
      cv_blk.setOnes();
      if (rows == 0) continue;
      c_blk.topLeftCorner(rows, n_).noalias() = -lj.task.d * null_;
      cv_blk.head(rows) = lj.task.f - lj.task.d * x_;
      if (j < p) {
        cv_blk.head(rows) += lj.slack.head(rows);
      } else {
        c_blk.block(0, n_, rows, rows).setIdentity();
      }
    }
    st = lv.qp_b->solve(lv.h_b, lv.g_b, lv.c_b, lv.cv_b, lv.y_b, false);
    lv.report.qp_iterations += lv.qp_b->last_iterations();
    lv.report.phase = HqpPhase::kSlack;
    if (st != QpStatus::kOptimal) {
      lv.report.ok = false;
      return false;
    }
    x_.noalias() += null_ * lv.y_b.head(n_);
    lv.slack.head(m_in) = lv.y_b.segment(n_, m_in);
  }
  null_ = null_next;
  lv.report.ok = true;
  lv.report.eq_residual_sq = m_eq > 0 ? (t.a * x_ - t.b).squaredNorm() : 0.0;
  lv.report.slack_sq = lv.slack.squaredNorm();
  return true;
}

}  // namespace sf::host
