#include "sf/host/plane_fit.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace sf::host {

PlaneFitResult PlaneFit::fit(const Eigen::Ref<const Eigen::Matrix3Xd> &points, double degenerate_tol_m2) {
  PlaneFitResult res;
  const Eigen::Index n = points.cols();
  if (n > 0) res.centroid = points.rowwise().sum() / static_cast<double>(n);
  if (n < 3) {
    res.status = PlaneFitStatus::kHeldTooFewPoints;
    res.normal = last_normal_;
    return res;
  }
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d d = points.col(i) - res.centroid;
    scatter += d * d.transpose();
  }
  // Fixed-size self-adjoint solver: closed form, no allocation.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(scatter);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  if (ev(1) / static_cast<double>(n) < degenerate_tol_m2) {
    res.status = PlaneFitStatus::kHeldDegenerate;
    res.normal = last_normal_;
    return res;
  }
  Eigen::Vector3d normal = eig.eigenvectors().col(0).normalized();
  if (normal.z() < 0.0) normal = -normal;
  res.status = PlaneFitStatus::kFitted;
  res.normal = normal;
  // From the distances themselves: sqrt(smallest eigenvalue) loses half the digits.
  double sum_sq = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = (points.col(i) - res.centroid).dot(normal);
    sum_sq += d * d;
  }
  res.rms_residual_m = std::sqrt(sum_sq / static_cast<double>(n));
  last_normal_ = normal;
  return res;
}

}  // namespace sf::host
