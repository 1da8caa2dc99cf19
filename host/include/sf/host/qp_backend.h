// A dense convex QP with inequality constraints only, of fixed dimensions:
//     min 1/2 y' H y + g' y    s.t.   C y + c >= 0
// The hierarchical solver poses every level in this form; the backend is swappable so the
// benchmark can compare solvers on the very same problems.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

namespace sf::host {

enum class QpSolverKind { kEiquadprog, kProxsuite };

const char *qp_solver_name(QpSolverKind kind);
// Parses "eiquadprog" / "proxsuite"; returns false for anything else.
bool parse_qp_solver(const std::string &name, QpSolverKind &out);

enum class QpStatus { kOptimal, kInfeasible, kFailed };

class QpBackend {
 public:
  virtual ~QpBackend() = default;
  // H must be symmetric positive definite for eiquadprog (the caller regularises). Sizes
  // must equal the construction sizes.
  virtual QpStatus solve(const Eigen::MatrixXd &h, const Eigen::VectorXd &g, const Eigen::MatrixXd &c_mat,
                         const Eigen::VectorXd &c_vec, Eigen::VectorXd &y) = 0;
  virtual int last_iterations() const = 0;
};

std::unique_ptr<QpBackend> make_qp_backend(QpSolverKind kind, int n_vars, int n_ineq);

// Defined in their own translation units (proxsuite is slow to compile).
std::unique_ptr<QpBackend> make_eiquadprog_backend(int n_vars, int n_ineq);
std::unique_ptr<QpBackend> make_proxsuite_backend(int n_vars, int n_ineq);

}  // namespace sf::host
