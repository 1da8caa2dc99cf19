// Strict hierarchical QP (lexicographic least squares with inequalities and slacks).
//
// Level p holds an equality task A_p x = b_p (least squares) and an inequality task
// D_p x <= f_p (relaxed by slacks w_p, ||w_p||^2 minimised together with the equality
// residual). Each level is solved optimally inside the optimal set of all levels above:
//     x = x* + Z z,   Z = orthonormal basis of the null space of the equality tasks above,
//     D_j x <= f_j + w*_j for every level j above (their slacks kept, never re-opened).
// The optimal set of level p is {x : A_p x = A_p x*, D_p x <= f_p + w*_p} (the objective is
// strictly convex in (A_p x, w)), so the next level only needs Z and the fixed slacks.
// Working in the basis keeps every QP as small as the freedom left (12, 6, 0 variables for
// the standing WBC instead of 30).
//
// Per level, phase A first tries the cheap exact case: the least-squares step of the
// equality task (QR, min-norm) plus the smallest null-space correction that satisfies every
// inequality hard (QP with H = I; no QP at all where the LS point already meets every row,
// within the feasibility tolerance). If that QP is feasible its objective attains the lower
// bound (LS residual, zero slack), so it is optimal. Otherwise phase B solves the level's
// full QP in (z, w).
//
// Cost (bench_walk): the LS step comes from the QR of (A Z)' itself (A Z Q = P R', a
// triangular solve at full row rank), the null-space basis from its first rank reflectors
// only, and every level's inequality rows are carried down in the current basis (D Z,
// updated by Q2) instead of formed again from D for every QP.
//
// All buffers have fixed capacity (Eigen's fixed-max-size dynamic matrices, and one QP
// workspace per possible QP size, all sized at construction): solve() performs no heap
// allocation whatever the ranks and the active rows.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sf/host/qp_backend.h"

namespace sf::host {

constexpr int kHqpMaxVars = 32;
constexpr int kHqpMaxRows = 72;

using HqpMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kHqpMaxRows, kHqpMaxVars>;
using HqpVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kHqpMaxRows, 1>;
using HqpSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kHqpMaxVars, kHqpMaxVars>;
using HqpVarVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kHqpMaxVars, 1>;

struct HqpLevelCapacity {
  int eq_rows = 0;
  int ineq_rows = 0;
};

// The task of one level. Call set_rows() each time (within capacity), then fill A, b, D, f.
struct HqpTask {
  HqpMatrix a;
  HqpVector b;
  HqpMatrix d;
  HqpVector f;
  void set_rows(int eq_rows, int ineq_rows, int n_vars);  // zero-filled
  int eq_rows() const { return static_cast<int>(a.rows()); }
  int ineq_rows() const { return static_cast<int>(d.rows()); }
};

enum class HqpPhase { kExact, kSlack };

struct HqpLevelReport {
  HqpPhase phase = HqpPhase::kExact;
  bool ok = false;
  double eq_residual_sq = 0.0;  // ||A x - b||^2 at the final solution... of this level
  double slack_sq = 0.0;        // ||w||^2
  int rank = 0;                 // rank of this level's equality task in the remaining space
  double min_pivot = 0.0;       // smallest kept |R_kk| of that rank decision, over the rows' scale
  int qp_iterations = 0;
  QpStatus qp_status = QpStatus::kOptimal;  // of the last QP of this level
};

// The ridge added to the slack phase's Hessian M'M (whose null space, the freedom left to the
// levels below, has no curvature; eiquadprog needs H > 0 and a condition number it can work
// with). max_diagonal: the largest diagonal entry of M'M.
double hqp_slack_ridge(double max_diagonal);

class HierarchicalQp {
 public:
  HierarchicalQp(int n_vars, const std::vector<HqpLevelCapacity> &levels,
                 QpSolverKind solver = QpSolverKind::kEiquadprog);
  ~HierarchicalQp();
  HierarchicalQp(const HierarchicalQp &) = delete;
  HierarchicalQp &operator=(const HierarchicalQp &) = delete;

  int n_vars() const { return n_; }
  int num_levels() const { return static_cast<int>(levels_.size()); }
  HqpTask &task(int level);
  const HqpTask &task(int level) const;

  // Solves all levels in order. Returns false when a QP failed numerically; the report of
  // that level says so and x() holds the solution of the levels above it.
  bool solve();
  // Solves only the first `n_levels` levels (for studying lexicographic optimality).
  bool solve_levels(int n_levels);

  const Eigen::VectorXd &x() const { return x_; }
  const HqpLevelReport &report(int level) const;
  const Eigen::VectorXd &slack(int level) const;
  void set_rank_tolerance(double tol) { rank_tol_ = tol; }

 private:
  struct Level;
  bool solve_level(int p);
  // Whether x meets every inequality of levels 0..p (the held bounds above p) within feas_tol_.
  bool satisfies_inequalities(int p, const Eigen::VectorXd &x) const;

  int n_;
  double rank_tol_ = 1e-9;
  std::vector<std::unique_ptr<Level>> levels_;
  Eigen::VectorXd x_;
  Eigen::VectorXd x_p_;  // least-squares point of the level being solved
  HqpSquare basis_;      // n x r: orthonormal basis of the space left by the levels solved
  double feas_tol_ = 1e-9;
};

}  // namespace sf::host
