// The "standard controller" normal: one plane fitted through the contact points.
//
// Fit: least squares in the orthogonal sense (the normal is the eigenvector of the smallest
// eigenvalue of the points' scatter matrix), oriented so n_z > 0.
// Fallback, fewer than 3 contacts or (near) collinear points (the plane is not determined):
// the last normal fitted from a well-posed set is held; before any, the world vertical.
#pragma once

#include <Eigen/Core>

namespace sf::host {

enum class PlaneFitStatus { kFitted, kHeldTooFewPoints, kHeldDegenerate };

struct PlaneFitResult {
  PlaneFitStatus status = PlaneFitStatus::kHeldTooFewPoints;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double rms_residual_m = 0.0;  // orthogonal distance of the points to the plane
};

class PlaneFit {
 public:
  // points: 3 x n (columns = contact positions in W), n <= 4 for a quadruped but any n works.
  // Degenerate when the second smallest eigenvalue is below degenerate_tol_m2 (points on a line).
  PlaneFitResult fit(const Eigen::Ref<const Eigen::Matrix3Xd> &points, double degenerate_tol_m2 = 1e-6);
  const Eigen::Vector3d &last_normal() const { return last_normal_; }

 private:
  Eigen::Vector3d last_normal_ = Eigen::Vector3d::UnitZ();
};

}  // namespace sf::host
