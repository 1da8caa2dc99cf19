// The standing problem both WBC benchmarks solve (ours in bench_wbc.cpp, TSID's in
// bench_wbc_tsid.cpp): ANYmal on four feet on the V planks (left feet on the 30 deg plank,
// right feet on the 19 deg one), the reference at the nominal stance, and one deterministic
// sequence of noisy states so every tick is a fresh problem and both see the same ones.
#pragma once

#include <cmath>
#include <random>

#include "sf/host/wbc.h"

namespace sf::host::bench {

constexpr int kWarmupTicks = 200;  // not timed: caches, page faults, solver workspaces

struct Scenario {
  VectorQ q0;
  WbcReference ref;
  ContactInput contacts;
};

inline Scenario v_planks(RobotModel &model) {
  Scenario s;
  s.q0 = model.standing_configuration(0.6, -1.2);
  model.update(s.q0, VectorV::Zero());
  s.ref.com_pos_w = model.com_w();
  s.ref.base_quat_wb = Eigen::Quaterniond(model.r_wb());
  const double l = 30.0 * M_PI / 180.0, r = 19.0 * M_PI / 180.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    s.ref.foot_pos_w[leg] = model.leg(leg).ankle_pos_w;
    const bool left = leg == 0 || leg == 2;
    s.contacts.sensed_normal_w[leg] =
        left ? Eigen::Vector3d(0, -std::sin(l), std::cos(l)) : Eigen::Vector3d(0, std::sin(r), std::cos(r));
    s.contacts.sensed_normal_valid[leg] = true;
  }
  return s;
}

// Nominal stance plus Gaussian noise: 0.05 (m|rad)/s on every velocity, 0.01 rad on every
// joint; the base pose stays nominal. Same seed, same sequence.
class StateSequence {
 public:
  explicit StateSequence(const VectorQ &q0) : q0_(q0), rng_(1234) {}
  void next(VectorQ &q, VectorV &v) {
    q = q0_;
    for (int k = 0; k < kNv; ++k) v(k) = 0.05 * g_(rng_);
    for (int k = 7; k < kNq; ++k) q(k) += 0.01 * g_(rng_);
  }

 private:
  VectorQ q0_;
  std::mt19937 rng_;
  std::normal_distribution<double> g_{0.0, 1.0};
};

}  // namespace sf::host::bench
