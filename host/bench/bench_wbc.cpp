// wbc.update_us_median / wbc.update_us_p99: one full controller tick (Pinocchio terms, plane
// fit, task assembly, all three HQP levels, torques) for ANYmal standing on four feet on the
// V planks (30 / 19 deg, terrain-aware mode, sensed normals), with small deterministic state
// noise so every tick is a fresh problem. The same run is repeated with proxsuite as the QP
// backend (wbc.update_us_median_proxsuite) to justify the solver choice, and the model terms
// alone are timed (wbc.model_us_median).
//
// TSID (wbc.tsid_us_median) is not measured: PyPI's `tsid` wheel holds only the Python
// bindings and needs `libtsid`, which PyPI ships as a source distribution only (no wheel);
// building it from source is outside the project's install step. See host/README.md.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "sf/host/wbc.h"

namespace {

using namespace sf::host;
using Clock = std::chrono::steady_clock;

struct Stats {
  double median_us, p99_us;
};

Stats stats(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t[static_cast<size_t>(0.99 * static_cast<double>(t.size()))]};
}

void emit(const char* name, double value, const char* unit) {
  std::printf("{\"name\": \"%s\", \"value\": %.3f, \"unit\": \"%s\"}\n", name, value, unit);
}

struct Scenario {
  VectorQ q0;
  WbcReference ref;
  ContactInput contacts;
};

Scenario v_planks(RobotModel& model) {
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

std::vector<double> run(RobotModel& model, const Scenario& sc, QpSolverKind solver, int ticks,
                        int* failures) {
  WbcSettings settings;
  settings.solver = solver;
  WholeBodyController wbc(model, settings);
  WbcOutput out;
  std::mt19937 rng(1234);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> t;
  t.reserve(static_cast<size_t>(ticks));
  *failures = 0;
  for (int i = 0; i < ticks + 200; ++i) {
    VectorQ q = sc.q0;
    VectorV v;
    for (int k = 0; k < kNv; ++k) v(k) = 0.05 * g(rng);
    for (int k = 7; k < kNq; ++k) q(k) += 0.01 * g(rng);
    const auto t0 = Clock::now();
    const bool ok = wbc.update(q, v, sc.contacts, sc.ref, out);
    const auto t1 = Clock::now();
    if (i < 200) continue;  // warm-up: caches, page faults
    *failures += ok ? 0 : 1;
    t.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return t;
}

}  // namespace

int main() {
  RobotModel model(load_robot_params(default_robot_params_path(), default_share_dir()));
  const Scenario sc = v_planks(model);

  int failures = 0;
  const Stats eiq = stats(run(model, sc, QpSolverKind::kEiquadprog, 5000, &failures));
  emit("wbc.update_us_median", eiq.median_us, "us");
  emit("wbc.update_us_p99", eiq.p99_us, "us");
  emit("wbc.update_failures", failures, "count");

  int prox_failures = 0;
  const Stats prox = stats(run(model, sc, QpSolverKind::kProxsuite, 1000, &prox_failures));
  emit("wbc.update_us_median_proxsuite", prox.median_us, "us");
  emit("wbc.update_us_p99_proxsuite", prox.p99_us, "us");
  emit("wbc.update_failures_proxsuite", prox_failures, "count");

  std::vector<double> tm;
  for (int i = 0; i < 5000; ++i) {
    const auto t0 = Clock::now();
    model.update(sc.q0, VectorV::Zero());
    tm.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  emit("wbc.model_us_median", stats(tm).median_us, "us");
  std::fprintf(stderr, "bench_wbc: wbc.tsid_us_median not measured: libtsid has no wheel on PyPI "
                       "(sdist only), see host/README.md\n");
  return failures == 0 ? 0 : 1;
}
