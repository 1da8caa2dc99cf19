// eiquadprog (Goldfarb-Idnani dual active set) behind QpBackend. The fast variant keeps all
// of its workspace from reset(), so repeated solves of one size allocate nothing.
#include <eiquadprog/eiquadprog-fast.hpp>

#include "sf/host/qp_backend.h"

namespace sf::host {
namespace {

namespace eq = eiquadprog::solvers;

class EiquadprogBackend final : public QpBackend {
 public:
  EiquadprogBackend(int n_vars, int n_ineq) : ce_(0, n_vars), ce0_(0) {
    solver_.reset(static_cast<size_t>(n_vars), 0, static_cast<size_t>(n_ineq));
  }

  QpStatus solve(const Eigen::MatrixXd &h, const Eigen::VectorXd &g, const Eigen::MatrixXd &c_mat,
                 const Eigen::VectorXd &c_vec, Eigen::VectorXd &y) override {
    // eiquadprog could take the inverse Cholesky factor (I for the H = I of phase A), but that
    // code path evaluates J (J' g) through a heap temporary; factoring is allocation-free.
    solver_.is_inverse_provided_ = false;
    // Goldfarb-Idnani's inner loops do not count iterations: a NaN would never leave them.
    if (!h.allFinite() || !g.allFinite() || !c_mat.allFinite() || !c_vec.allFinite()) return QpStatus::kFailed;
    const eq::EiquadprogFast_status st = solver_.solve_quadprog(h, g, ce_, ce0_, c_mat, c_vec, y);
    switch (st) {
      case eq::EIQUADPROG_FAST_OPTIMAL: return QpStatus::kOptimal;
      case eq::EIQUADPROG_FAST_INFEASIBLE: return QpStatus::kInfeasible;
      default: return QpStatus::kFailed;
    }
  }
  int last_iterations() const override { return solver_.getIteratios(); }

 private:
  eq::EiquadprogFast solver_;
  Eigen::MatrixXd ce_;
  Eigen::VectorXd ce0_;
};

}  // namespace

std::unique_ptr<QpBackend> make_eiquadprog_backend(int n_vars, int n_ineq) {
  return std::make_unique<EiquadprogBackend>(n_vars, n_ineq);
}

std::unique_ptr<QpBackend> make_qp_backend(QpSolverKind kind, int n_vars, int n_ineq) {
  return kind == QpSolverKind::kEiquadprog ? make_eiquadprog_backend(n_vars, n_ineq)
                                           : make_proxsuite_backend(n_vars, n_ineq);
}

}  // namespace sf::host
