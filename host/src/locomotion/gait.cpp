#include "sf/host/gait.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace sf::host {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double frac(double x) { return x - std::floor(x); }

}  // namespace

TrotGait::TrotGait(const GaitSettings &s) : s_(s) {
  if (!(s.period_s > 0.1 && s.period_s <= 5.0)) throw std::invalid_argument("gait period must be in (0.1, 5] s");
  if (!(s.duty > 0.5 && s.duty <= 0.9)) throw std::invalid_argument("gait duty must be in (0.5, 0.9]");
}

double TrotGait::offset(int leg) {
  // Canonical order LF, RF, LH, RH: LF and RH form pair A, RF and LH pair B.
  return (leg == 0 || leg == 3) ? 0.0 : 0.5;
}

void TrotGait::start(double t_s) {
  if (walking(t_s)) {  // already trotting: a new start only cancels a pending stop
    stop_at_s_ = kInf;
    return;
  }
  started_ = true;
  t0_ = t_s;
  stop_at_s_ = kInf;
}

void TrotGait::request_stop(double t_s) {
  if (!walking(t_s) || stop_at_s_ != kInf) return;
  // The latest end of a swing in progress, or now when every foot is in stance.
  double end = t_s;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegSchedule l = this->leg(leg, t_s);
    if (l.swing) end = std::max(end, t_s + l.remaining_s);
  }
  stop_at_s_ = end;
}

bool TrotGait::walking(double t_s) const { return started_ && t_s < stop_at_s_; }

LegSchedule TrotGait::leg(int leg, double t_s) const {
  LegSchedule out;
  if (!walking(t_s)) {
    out.remaining_s = out.duration_s = kInf;
    return out;
  }
  const double c = frac((t_s - t0_) / s_.period_s - offset(leg));
  const double swing_frac = 1.0 - s_.duty;
  if (c < swing_frac) {
    out.swing = true;
    out.phase = c / swing_frac;
    out.duration_s = swing_duration_s();
    out.remaining_s = (swing_frac - c) * s_.period_s;
  } else {
    out.phase = (c - swing_frac) / s_.duty;
    out.duration_s = stance_duration_s();
    out.remaining_s = (1.0 - c) * s_.period_s;
    // Pair B's first stance (before its first swing) has no beginning: report it as the
    // stance it would be. A pending stop ends no stance early.
  }
  if (stop_at_s_ != kInf && !out.swing) {
    out.remaining_s = kInf;
    out.duration_s = kInf;
  }
  return out;
}

}  // namespace sf::host
