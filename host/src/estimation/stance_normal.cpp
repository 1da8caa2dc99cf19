#include "sf/host/stance_normal.h"

#include <algorithm>
#include <stdexcept>

namespace sf::host {

StanceNormalFilter::StanceNormalFilter(double time_constant_s, double settle_s)
    : time_constant_s_(time_constant_s), settle_s_(settle_s) {
  if (!(time_constant_s >= 0.0)) throw std::invalid_argument("stance normal filter: time constant must be >= 0");
  if (!(settle_s >= 0.0)) throw std::invalid_argument("stance normal filter: settle time must be >= 0");
}

const Eigen::Vector3d &StanceNormalFilter::update(const Eigen::Vector3d &sensed_w, double dt_s) {
  const double n = sensed_w.norm();
  if (!(n > 0.0)) return normal_w_;  // no direction in it: keep what we have
  const Eigen::Vector3d unit = sensed_w / n;
  if (initialised_) stance_s_ += dt_s;
  if (!initialised_ || time_constant_s_ <= 0.0 || stance_s_ < settle_s_ - 1e-9) {  // settling: as sensed
    normal_w_ = unit;
    initialised_ = true;
    return normal_w_;
  }
  // First order on the sphere: a step of dt / (tau + dt) along the chord, back to unit length
  // (exact enough for the small angles between two 400 Hz samples).
  const double alpha = std::clamp(dt_s / (time_constant_s_ + dt_s), 0.0, 1.0);
  const Eigen::Vector3d blended = normal_w_ + alpha * (unit - normal_w_);
  if (blended.norm() > 1e-9) normal_w_ = blended.normalized();
  return normal_w_;
}

}  // namespace sf::host
