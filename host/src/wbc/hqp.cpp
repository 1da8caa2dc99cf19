#include "sf/host/hqp.h"

#include <Eigen/Householder>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sf::host {

using HqpMatrixT = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kHqpMaxVars, kHqpMaxRows>;

void HqpTask::set_rows(int eq_rows, int ineq_rows, int n_vars) {
  a.setZero(eq_rows, n_vars);
  b.setZero(eq_rows);
  d.setZero(ineq_rows, n_vars);
  f.setZero(ineq_rows);
}

namespace {

// One QP of a fixed size: min 1/2 y'Hy + g'y s.t. C y + c >= 0.
struct QpSlot {
  std::unique_ptr<QpBackend> qp;
  Eigen::MatrixXd h, c;
  Eigen::VectorXd g, cv, y;
  void init(QpSolverKind kind, int dim, int n_ineq) {
    qp = make_qp_backend(kind, dim, n_ineq);
    h = Eigen::MatrixXd::Identity(dim, dim);
    c = Eigen::MatrixXd::Zero(n_ineq, dim);
    g = Eigen::VectorXd::Zero(dim);
    cv = Eigen::VectorXd::Zero(n_ineq);
    y = Eigen::VectorXd::Zero(dim);
  }
};

}  // namespace

struct HierarchicalQp::Level {
  explicit Level(int n_vars) : qr_t(n_vars, kHqpMaxRows), qr_b(kHqpMaxRows, n_vars) {}
  HqpLevelCapacity cap;
  int ineq_offset = 0;  // first row of this level's inequalities in the stacked constraints
  int ineq_total = 0;   // rows of all inequalities down to this level
  HqpTask task;
  HqpLevelReport report;
  Eigen::VectorXd slack;  // capacity rows; rows beyond the task's ineq_rows stay 0
  // Bound this level's inequalities are held to by the levels below: f + w*, widened to
  // D x* (+ a round-off margin) wherever a QP returned a point violating them by its own
  // tolerance; otherwise a lower level could start from an infeasible point in a direction
  // it cannot move and wrongly call its problem infeasible.
  Eigen::VectorXd held;
  // This level's inequality rows in the space left, D Z: for the basis Z of the level being
  // solved (d_z) and for the one it leaves (d_z_next). Carried down level by level
  // (D Z' = (D Z) Q2, r columns instead of n), not formed again from D for every QP.
  HqpMatrix d_z, d_z_next;
  // Workspaces by size: exact phase has r' variables (the space left after this level's
  // equalities), slack phase r + cap.ineq_rows; index = r' or r, 0..n.
  std::vector<QpSlot> exact, slack_phase;
  Eigen::ColPivHouseholderQR<HqpMatrixT> qr_t;  // of (A Z)': rank, row space, null space
  Eigen::HouseholderQR<HqpMatrix> qr_b;         // least squares in the row space
};

double hqp_slack_ridge(double max_diagonal) {
  // Relative to the Hessian's own scale: in the space left by the levels above, a unit step
  // is mostly a contact force change of 1 N, so M'M is ~0.01-0.1 and an absolute ridge would
  // leave it ill-conditioned (1e11, measured on a walking tick where eiquadprog then never
  // returned: hqp_hung_slack_phase.bin).
  constexpr double kRelative = 1e-8, kFloor = 1e-12;
  return std::max(kRelative * max_diagonal, kFloor);
}

namespace {
// The inequality rows of levels 0..p for a QP over z with x = x0 + Z z (Z: the basis of the
// level being solved, or with `next` the one it leaves), in eiquadprog's form C z + cv >= 0:
// D_j x <= held_j for the levels above p, D_p x <= f_p for level p. Rows past a level's own
// count are padding that is never active (0 z + 1 >= 0).
template <typename Levels, typename Point>
void fill_inequalities(const Levels &levels, int p, bool next, const Point &x0, QpSlot &s) {
  for (int j = 0; j <= p; ++j) {
    const auto &lj = *levels[static_cast<size_t>(j)];
    const int rows = lj.task.ineq_rows();
    auto c_blk = s.c.middleRows(lj.ineq_offset, lj.cap.ineq_rows);
    auto cv_blk = s.cv.segment(lj.ineq_offset, lj.cap.ineq_rows);
    c_blk.setZero();
    cv_blk.setOnes();
    if (rows == 0) continue;
    const HqpMatrix &d_z = next ? lj.d_z_next : lj.d_z;
    c_blk.topLeftCorner(rows, d_z.cols()) = -d_z;
    cv_blk.head(rows) = (j < p ? lj.held.head(rows) : lj.task.f) - lj.task.d * x0;
  }
}
}  // namespace

HierarchicalQp::HierarchicalQp(int n_vars, const std::vector<HqpLevelCapacity> &levels, QpSolverKind solver)
    : n_(n_vars), x_(Eigen::VectorXd::Zero(n_vars)), x_p_(Eigen::VectorXd::Zero(n_vars)) {
  if (n_vars <= 0 || n_vars > kHqpMaxVars) {
    throw std::invalid_argument("HierarchicalQp: n_vars " + std::to_string(n_vars) + " outside 1.." +
                                std::to_string(kHqpMaxVars));
  }
  int offset = 0;
  for (const HqpLevelCapacity &cap : levels) {
    if (cap.eq_rows < 0 || cap.eq_rows > kHqpMaxRows || cap.ineq_rows < 0 || cap.ineq_rows > kHqpMaxRows) {
      throw std::invalid_argument("HierarchicalQp: level capacity outside 0.." + std::to_string(kHqpMaxRows) + " rows");
    }
    auto l = std::make_unique<Level>(n_vars);
    l->cap = cap;
    l->ineq_offset = offset;
    offset += cap.ineq_rows;
    l->ineq_total = offset;
    l->task.set_rows(cap.eq_rows, cap.ineq_rows, n_vars);
    l->slack = Eigen::VectorXd::Zero(cap.ineq_rows);
    l->held = Eigen::VectorXd::Zero(cap.ineq_rows);
    l->exact.resize(static_cast<size_t>(n_vars) + 1);
    l->slack_phase.resize(static_cast<size_t>(n_vars) + 1);
    for (int r = 0; r <= n_vars; ++r) {
      if (r > 0 && offset > 0) l->exact[static_cast<size_t>(r)].init(solver, r, offset);
      if (r + cap.ineq_rows > 0) {
        l->slack_phase[static_cast<size_t>(r)].init(solver, r + cap.ineq_rows, offset);
      }
    }
    levels_.push_back(std::move(l));
  }
}

HierarchicalQp::~HierarchicalQp() = default;

HqpTask &HierarchicalQp::task(int level) { return levels_.at(static_cast<size_t>(level))->task; }
const HqpTask &HierarchicalQp::task(int level) const { return levels_.at(static_cast<size_t>(level))->task; }
const HqpLevelReport &HierarchicalQp::report(int level) const { return levels_.at(static_cast<size_t>(level))->report; }
const Eigen::VectorXd &HierarchicalQp::slack(int level) const { return levels_.at(static_cast<size_t>(level))->slack; }

bool HierarchicalQp::solve() { return solve_levels(num_levels()); }

bool HierarchicalQp::solve_levels(int n_levels) {
  x_.setZero();
  basis_.setIdentity(n_, n_);
  for (auto &l : levels_) {
    l->report = HqpLevelReport{};
    l->slack.setZero();
  }
  for (int p = 0; p < n_levels && p < num_levels(); ++p) {
    const Level &l = *levels_[static_cast<size_t>(p)];
    if (l.task.eq_rows() > l.cap.eq_rows || l.task.ineq_rows() > l.cap.ineq_rows || l.task.a.cols() != n_ ||
        l.task.d.cols() != n_) {
      return false;  // task resized beyond its capacity: a programming error upstream
    }
    if (!solve_level(p)) return false;
  }
  return true;
}

bool HierarchicalQp::satisfies_inequalities(int p, const Eigen::VectorXd &x) const {
  for (int j = 0; j <= p; ++j) {
    const Level &lj = *levels_[static_cast<size_t>(j)];
    const int rows = lj.task.ineq_rows();
    if (rows == 0) continue;
    const double worst =
        j < p ? (lj.task.d * x - lj.held.head(rows)).maxCoeff() : (lj.task.d * x - lj.task.f).maxCoeff();
    if (!(worst <= feas_tol_ * (1.0 + lj.task.f.cwiseAbs().maxCoeff()))) return false;
  }
  return true;
}

bool HierarchicalQp::solve_level(int p) {
  Level &lv = *levels_[static_cast<size_t>(p)];
  const HqpTask &t = lv.task;
  const int m_eq = t.eq_rows();
  const int m_in = t.ineq_rows();
  const int r = static_cast<int>(basis_.cols());
  const bool first = p == 0;  // Z = I and x* = 0: no products with them

  // Equality task in the space left: M z = rhs with x = x* + Z z; this level's inequality
  // rows in it too.
  HqpMatrix m;
  HqpVector rhs = t.b;
  if (first) {
    m = t.a;
    lv.d_z = t.d;
  } else {
    m.noalias() = t.a * basis_;
    rhs.noalias() -= t.a * x_;
    lv.d_z.noalias() = t.d * basis_;
  }

  // Row space of M (rank k), a basis Q2 of its null space and the min-norm LS step z0. With
  // M' P = Q R: M Q = P R', so the step needs no product with Q, only Q's first k reflectors
  // (the others only turn Q2 within the same null space).
  HqpVarVector z0 = HqpVarVector::Zero(r);
  HqpSquare q2;  // r x (r - k); unset while k = 0 (then Q2 = I)
  int k = 0;
  if (m_eq > 0 && r > 0) {
    lv.qr_t.compute(m.transpose());
    // Rank against an absolute scale (the task's own rows), not Eigen's default relative to
    // the largest pivot: once the space left is (numerically) empty, M is all round-off and
    // must come out as rank 0.
    const double scale = std::max(1.0, t.a.rowwise().norm().maxCoeff());
    const auto r_diag = lv.qr_t.matrixQR().diagonal();
    while (k < r_diag.size() && std::abs(r_diag(k)) > rank_tol_ * scale) ++k;
    lv.report.min_pivot = k > 0 ? std::abs(r_diag(k - 1)) / scale : 0.0;
    if (k > 0) {
      // LS in the row space: min ||R_k' y - P' rhs|| with R_k = the first k rows of R, by
      // triangular substitution when M has full row rank, else by QR.
      HqpVector rhs_p;
      rhs_p.noalias() = lv.qr_t.colsPermutation().transpose() * rhs;
      const auto r_k = lv.qr_t.matrixQR().topLeftCorner(k, m_eq);
      if (k == m_eq) {
        z0.head(k) = r_k.template triangularView<Eigen::Upper>().transpose().solve(rhs_p);
      } else {
        HqpMatrix r_kt;
        r_kt = r_k.transpose().template triangularView<Eigen::Lower>();
        lv.qr_b.compute(r_kt);
        z0.head(k) = lv.qr_b.solve(rhs_p);
      }
      const auto q_k = lv.qr_t.householderQ().setLength(k);
      z0.applyOnTheLeft(q_k);
      q2.setZero(r, r - k);
      q2.bottomRows(r - k).setIdentity();
      q2.applyOnTheLeft(q_k);
    }
  }
  lv.report.rank = k;
  const int r_next = r - k;
  HqpSquare basis_next;
  if (k == 0) {
    basis_next = basis_;
  } else if (first) {
    basis_next = q2;
  } else {
    basis_next.noalias() = basis_ * q2;
  }
  if (first) {
    x_p_ = z0;
  } else {
    x_p_ = x_;
    x_p_.noalias() += basis_ * z0;
  }

  // The inequality rows of every level so far in the space this level leaves (for phase A's
  // QP and for the levels below).
  bool next_rows_ready = false;
  const auto carry_rows_down = [&] {
    if (next_rows_ready) return;
    next_rows_ready = true;
    for (int j = 0; j <= p; ++j) {
      Level &lj = *levels_[static_cast<size_t>(j)];
      if (lj.task.ineq_rows() == 0) continue;
      if (k == 0) {
        lj.d_z_next = lj.d_z;
      } else {
        lj.d_z_next.noalias() = lj.d_z * q2;
      }
    }
  };

  // Phase A: x = x_p + Z' z, min ||z||^2, every inequality hard (this level's without slack).
  // z = 0 first: where the LS point meets every row no QP is needed.
  bool exact_ok = lv.ineq_total == 0 || satisfies_inequalities(p, x_p_);
  if (!exact_ok && r_next > 0) {
    carry_rows_down();
    QpSlot &s = lv.exact[static_cast<size_t>(r_next)];
    fill_inequalities(levels_, p, true, x_p_, s);
    lv.report.qp_status = s.qp->solve(s.h, s.g, s.c, s.cv, s.y);
    exact_ok = lv.report.qp_status == QpStatus::kOptimal;
    lv.report.qp_iterations = s.qp->last_iterations();
    if (exact_ok) x_p_.noalias() += basis_next * s.y;
  }

  if (exact_ok) {
    x_ = x_p_;
    lv.report.phase = HqpPhase::kExact;
  } else {
    // Phase B: (z, w) with x = x* + Z z:
    //   min ||M z - rhs||^2 + ||w||^2  s.t.  D_p x - f_p <= w,  D_j x <= f_j + w*_j (j < p).
    QpSlot &s = lv.slack_phase[static_cast<size_t>(r)];
    const int cap_in = lv.cap.ineq_rows;
    s.h.setZero();
    s.h.topLeftCorner(r, r).noalias() = m.transpose() * m;
    s.h.topLeftCorner(r, r).diagonal().array() += hqp_slack_ridge(r > 0 ? s.h.diagonal().head(r).maxCoeff() : 0.0);
    s.h.bottomRightCorner(cap_in, cap_in).setIdentity();
    s.g.setZero();
    s.g.head(r).noalias() = -m.transpose() * rhs;
    fill_inequalities(levels_, p, false, x_, s);
    // This level's rows get their slacks: D_p x - w <= f_p.
    if (m_in > 0) s.c.block(lv.ineq_offset, r, m_in, m_in).setIdentity();
    const QpStatus st = s.qp->solve(s.h, s.g, s.c, s.cv, s.y);
    lv.report.qp_status = st;
    lv.report.qp_iterations += s.qp->last_iterations();
    lv.report.phase = HqpPhase::kSlack;
    if (st != QpStatus::kOptimal) {
      lv.report.ok = false;
      return false;
    }
    if (first) {
      x_ = s.y.head(r);
    } else {
      x_.noalias() += basis_ * s.y.head(r);
    }
    lv.slack.head(m_in) = s.y.segment(r, m_in);
  }
  basis_ = basis_next;
  if (p + 1 < num_levels()) {
    carry_rows_down();
    for (int j = 0; j <= p; ++j) {
      Level &lj = *levels_[static_cast<size_t>(j)];
      if (lj.task.ineq_rows() > 0) lj.d_z = lj.d_z_next;
    }
  }
  lv.held.head(m_in) = t.f + lv.slack.head(m_in);
  for (int j = 0; j <= p; ++j) {
    Level &lj = *levels_[static_cast<size_t>(j)];
    const int rows = lj.task.ineq_rows();
    if (rows == 0) continue;
    lj.held.head(rows) =
        lj.held.head(rows).cwiseMax(lj.task.d * x_ + feas_tol_ * (1.0 + lj.task.f.cwiseAbs().array()).matrix());
  }
  lv.report.ok = true;
  lv.report.eq_residual_sq = m_eq > 0 ? (t.a * x_ - t.b).squaredNorm() : 0.0;
  lv.report.slack_sq = lv.slack.squaredNorm();
  return true;
}

}  // namespace sf::host
