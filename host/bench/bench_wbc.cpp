// wbc.update_us_median / wbc.update_us_p99: one full controller tick (Pinocchio terms, plane
// fit, task assembly, all three HQP levels, torques) for ANYmal standing on four feet on the
// V planks (30 / 19 deg, terrain-aware mode, sensed normals), with small deterministic state
// noise so every tick is a fresh problem. The same run is repeated with proxsuite as the QP
// backend (wbc.update_us_median_proxsuite) and with TSID's weighted formulation on the same
// robot and states (wbc.tsid_us_median, bench_wbc_tsid.cpp) to justify the solver choice, and
// the model terms alone are timed (wbc.model_us_median).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_wbc_tsid.h"
#include "sf/host/wbc.h"
#include "wbc_bench_scenario.h"

namespace {

using namespace sf::host;
using namespace sf::host::bench;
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

std::vector<double> run(RobotModel& model, const Scenario& sc, QpSolverKind solver, int ticks,
                        int* failures) {
  WbcSettings settings;
  settings.solver = solver;
  WholeBodyController wbc(model, settings);
  WbcOutput out;
  StateSequence states(sc.q0);
  VectorQ q;
  VectorV v;
  std::vector<double> t;
  t.reserve(static_cast<size_t>(ticks));
  *failures = 0;
  for (int i = 0; i < kWarmupTicks + ticks; ++i) {
    states.next(q, v);
    const auto t0 = Clock::now();
    const bool ok = wbc.update(q, v, sc.contacts, sc.ref, out);
    const auto t1 = Clock::now();
    if (i < kWarmupTicks) continue;
    *failures += ok ? 0 : 1;
    t.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return t;
}

}  // namespace

int main() {
  const RobotParams params = load_robot_params(default_robot_params_path(), default_share_dir());
  RobotModel model(params);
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

  // TSID on the same robot, settings and state sequence, in the same run (same machine load).
  const TsidRun tsid = run_tsid(params, WbcSettings{}, sc, 5000);
  const Stats ts = stats(tsid.tick_us);
  emit("wbc.tsid_us_median", ts.median_us, "us");
  emit("wbc.tsid_us_p99", ts.p99_us, "us");
  emit("wbc.tsid_failures", tsid.failures, "count");
  emit("wbc.tsid_force_balance_error_max_ppm", 1e6 * tsid.max_balance_error_rel, "ppm");
  emit("wbc.tsid_weight_deviation_max", tsid.max_weight_deviation_rel, "ratio");
  emit("wbc.tsid_weight_deviation_at_rest_ppm", 1e6 * tsid.rest_weight_deviation_rel, "ppm");
  std::fprintf(stderr, "bench_wbc: TSID solves one QP of %d variables, %d equalities, %d inequalities per tick\n",
               tsid.qp.variables, tsid.qp.equalities, tsid.qp.inequalities);
  emit("wbc.tsid_over_update_median", ts.median_us / eiq.median_us, "ratio");

  if (failures != 0) std::fprintf(stderr, "bench_wbc: %d of our WBC ticks failed\n", failures);
  if (tsid.failures != 0) {
    std::fprintf(stderr, "bench_wbc: %d TSID ticks failed, first: %s\n", tsid.failures,
                 tsid.first_failure.c_str());
  }
  return failures == 0 && tsid.failures == 0 ? 0 : 1;
}
