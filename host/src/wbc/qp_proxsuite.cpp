// proxsuite's dense ProxQP (primal-dual proximal augmented Lagrangian) behind QpBackend.
// C y + c >= 0 becomes  -c <= C y <= +inf.
#include <proxsuite/proxqp/dense/dense.hpp>

#include <limits>

#include "sf/host/qp_backend.h"

namespace sf::host {
namespace {

namespace pq = proxsuite::proxqp;

class ProxsuiteBackend final : public QpBackend {
 public:
  ProxsuiteBackend(int n_vars, int n_ineq)
      : qp_(n_vars, 0, n_ineq),
        lower_(n_ineq),
        upper_(Eigen::VectorXd::Constant(n_ineq, std::numeric_limits<double>::infinity())) {
    qp_.settings.eps_abs = 1e-9;
    qp_.settings.eps_rel = 0.0;
    qp_.settings.verbose = false;
    qp_.settings.initial_guess = pq::InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT;
  }

  QpStatus solve(const Eigen::MatrixXd &h, const Eigen::VectorXd &g, const Eigen::MatrixXd &c_mat,
                 const Eigen::VectorXd &c_vec, Eigen::VectorXd &y) override {
    lower_ = -c_vec;
    if (!initialised_) {
      qp_.init(h, g, std::nullopt, std::nullopt, c_mat, lower_, upper_);
      initialised_ = true;
    } else {
      qp_.update(h, g, std::nullopt, std::nullopt, c_mat, lower_, upper_);
    }
    qp_.solve();
    iterations_ = static_cast<int>(qp_.results.info.iter);
    const auto st = qp_.results.info.status;
    if (st == pq::QPSolverOutput::PROXQP_SOLVED) {
      y = qp_.results.x;
      return QpStatus::kOptimal;
    }
    if (st == pq::QPSolverOutput::PROXQP_PRIMAL_INFEASIBLE) return QpStatus::kInfeasible;
    return QpStatus::kFailed;
  }
  int last_iterations() const override { return iterations_; }

 private:
  pq::dense::QP<double> qp_;
  Eigen::VectorXd lower_, upper_;
  bool initialised_ = false;
  int iterations_ = 0;
};

}  // namespace

std::unique_ptr<QpBackend> make_proxsuite_backend(int n_vars, int n_ineq) {
  return std::make_unique<ProxsuiteBackend>(n_vars, n_ineq);
}

}  // namespace sf::host
