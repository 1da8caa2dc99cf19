// wbc.update_us_median / wbc.update_us_p99: one full controller tick (Pinocchio terms, plane
// fit, task assembly, all three HQP levels, torques) for ANYmal standing on four feet on the
// V planks (30 / 19 deg, terrain-aware mode, sensed normals), with small deterministic state
// noise so every tick is a fresh problem. TSID's weighted formulation solves the same robot
// and states interleaved with it (wbc.tsid_us_median, bench_wbc_tsid.cpp); the run is repeated
// with proxsuite as our QP backend (wbc.update_us_median_proxsuite) to justify the solver
// choice, and the model terms alone are timed (wbc.model_us_median).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "perf_report.h"
#include "bench_wbc_tsid.h"
#include "sf/host/wbc.h"
#include "wbc_bench_scenario.h"

namespace {

using namespace sf::host;
using namespace sf::host::bench;
using Clock = std::chrono::steady_clock;
using perf::emit;
using perf::percentile;

struct Stats {
  double median_us, p99_us;
};

Stats stats(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t[static_cast<size_t>(0.99 * static_cast<double>(t.size()))]};
}

// Our controller stepped through StateSequence(sc.q0): kWarmupTicks untimed at
// construction, then run(n) times the next n ticks.
class OurWbcBench {
 public:
  OurWbcBench(RobotModel &model, const Scenario &sc, QpSolverKind solver)
      : wbc_(model, settings_for(solver)), sc_(sc), states_(sc.q0) {
    for (int i = 0; i < kWarmupTicks; ++i) tick();
    failures = 0;  // warm-up solves are not counted, as before
  }
  void run(int ticks) {
    tick_us.reserve(tick_us.size() + static_cast<size_t>(ticks));
    for (int i = 0; i < ticks; ++i) tick_us.push_back(tick());
  }

  std::vector<double> tick_us;
  int failures = 0;

 private:
  static WbcSettings settings_for(QpSolverKind solver) {
    WbcSettings s;
    s.solver = solver;
    return s;
  }
  double tick() {
    states_.next(q_, v_);
    const auto t0 = Clock::now();
    const bool ok = wbc_.update(q_, v_, sc_.contacts, sc_.ref, out_);
    const auto t1 = Clock::now();
    failures += ok ? 0 : 1;
    return std::chrono::duration<double, std::micro>(t1 - t0).count();
  }

  WholeBodyController wbc_;
  const Scenario &sc_;
  StateSequence states_;
  WbcOutput out_;
  VectorQ q_;
  VectorV v_;
};

}  // namespace

int main() {
  const RobotParams params = load_robot_params(default_robot_params_path(), default_share_dir());
  RobotModel model(params);
  const Scenario sc = v_planks(model);

  // Ours and TSID alternate in blocks of 500 ticks over the same state sequence, so a load
  // change on this shared machine hits both and the ratio stays meaningful.
  OurWbcBench ours(model, sc, QpSolverKind::kEiquadprog);
  TsidBench tsid_bench(params, WbcSettings{}, sc);
  for (int block = 0; block < 10; ++block) {
    ours.run(500);
    tsid_bench.run(500);
  }
  const Stats eiq = stats(ours.tick_us);
  emit("wbc.update_us_median", eiq.median_us, "us");
  emit("wbc.update_us_p99", eiq.p99_us, "us");
  emit("wbc.update_failures", ours.failures, "count");

  OurWbcBench prox_bench(model, sc, QpSolverKind::kProxsuite);
  prox_bench.run(1000);
  const Stats prox = stats(prox_bench.tick_us);
  emit("wbc.update_us_median_proxsuite", prox.median_us, "us");
  emit("wbc.update_us_p99_proxsuite", prox.p99_us, "us");
  emit("wbc.update_failures_proxsuite", prox_bench.failures, "count");

  std::vector<double> tm;
  for (int i = 0; i < 5000; ++i) {
    const auto t0 = Clock::now();
    model.update(sc.q0, VectorV::Zero());
    tm.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  emit("wbc.model_us_median", stats(tm).median_us, "us");

  const TsidRun &tsid = tsid_bench.result();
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

  if (ours.failures != 0) std::fprintf(stderr, "bench_wbc: %d of our WBC ticks failed\n", ours.failures);
  if (tsid.failures != 0) {
    std::fprintf(stderr, "bench_wbc: %d TSID ticks failed, first: %s\n", tsid.failures, tsid.first_failure.c_str());
  }
  return ours.failures == 0 && tsid.failures == 0 ? 0 : 1;
}
