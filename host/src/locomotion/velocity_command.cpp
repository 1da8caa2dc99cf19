#include "sf/host/velocity_command.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sf::host {
namespace {

double lerp(double a, double b, double s) { return a + s * (b - a); }

double step_towards(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

}  // namespace

VelocityProfile::VelocityProfile(std::vector<VelocitySegment> segments) : segments_(std::move(segments)) {
  for (size_t i = 0; i < segments_.size(); ++i) {
    const VelocitySegment &s = segments_[i];
    const std::string name = "segment " + std::to_string(i);
    if (!std::isfinite(s.t_s) || s.t_s < 0.0) throw std::invalid_argument(name + ": t_s must be >= 0");
    if (!std::isfinite(s.ramp_s) || s.ramp_s < 0.0) throw std::invalid_argument(name + ": ramp_s must be >= 0");
    if (i > 0 && s.t_s <= segments_[i - 1].t_s) {
      throw std::invalid_argument(name + ": t_s must be after the previous segment's (" +
                                  std::to_string(segments_[i - 1].t_s) + " s)");
    }
    if (i + 1 < segments_.size() && segments_[i + 1].t_s > s.t_s && s.t_s + s.ramp_s > segments_[i + 1].t_s + 1e-9) {
      throw std::invalid_argument(name + ": its ramp ends after the next segment starts");
    }
  }
}

VelocityCommand VelocityProfile::at(double t_s) const {
  // The active segment is the last one started; it ramps from the previous segment's target
  // (the constructor guarantees each ramp ends before the next segment starts).
  size_t active = segments_.size();
  for (size_t i = 0; i < segments_.size() && t_s >= segments_[i].t_s; ++i) active = i;
  if (active == segments_.size()) return VelocityCommand{};  // standing before the first
  const VelocitySegment &s = segments_[active];
  const VelocityCommand from = active > 0 ? segments_[active - 1].target : VelocityCommand{};
  const double ramp = s.ramp_s > 0.0 ? std::clamp((t_s - s.t_s) / s.ramp_s, 0.0, 1.0) : 1.0;
  VelocityCommand now;
  now.vx_mps = lerp(from.vx_mps, s.target.vx_mps, ramp);
  now.vy_mps = lerp(from.vy_mps, s.target.vy_mps, ramp);
  now.wz_radps = lerp(from.wz_radps, s.target.wz_radps, ramp);
  now.walk = s.target.walk;
  return now;
}

const VelocityCommand &CommandShaper::update(const VelocityCommand &wanted, double dt_s) {
  const double vx = std::clamp(wanted.vx_mps, -limits_.vx_mps, limits_.vx_mps);
  const double vy = std::clamp(wanted.vy_mps, -limits_.vy_mps, limits_.vy_mps);
  const double wz = std::clamp(wanted.wz_radps, -limits_.wz_radps, limits_.wz_radps);
  clamped_ = vx != wanted.vx_mps || vy != wanted.vy_mps || wz != wanted.wz_radps;
  const double dv = limits_.lin_acc_mps2 * std::max(dt_s, 0.0);
  out_.vx_mps = step_towards(out_.vx_mps, vx, dv);
  out_.vy_mps = step_towards(out_.vy_mps, vy, dv);
  out_.wz_radps = step_towards(out_.wz_radps, wz, limits_.yaw_acc_radps2 * std::max(dt_s, 0.0));
  out_.walk = wanted.walk;
  return out_;
}

}  // namespace sf::host
