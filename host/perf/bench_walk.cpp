// wbc.walk_update_us_median / _p99: one WBC tick (Pinocchio terms, tasks, all HQP levels,
// torques) on the walking problem: ANYmal trotting on flat ground with two legs in swing
// (swing-leg position tasks, two contacts with their load bounds), the reference and the
// contact set from the walking controller fed a kinematic trot. Small deterministic state
// noise (the standing benchmark's sequence) makes every tick a fresh problem; only the ticks
// with exactly two swing legs are timed. wbc.walk_reference_us_median: the walking
// controller's own update (footholds, swing splines, schedule) per tick.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "perf_report.h"
#include "sf/host/walking.h"
#include "sf/host/wbc.h"
#include "wbc_bench_scenario.h"

namespace {

using namespace sf::host;
using Clock = std::chrono::steady_clock;
using perf::emit;
using perf::percentile;

}  // namespace

int main() {
  const RobotParams params = load_robot_params(default_robot_params_path(), default_share_dir());
  RobotModel model(params);
  const VectorQ q0 = model.standing_configuration(0.6, -1.2);
  model.update(q0, VectorV::Zero());
  WbcSettings ws;
  ws.mode = ControllerMode::kStandard;  // flat ground: the plane-fit normal for every foot
  WholeBodyController wbc(model, ws);
  WalkingSettings walk_settings;
  WalkingController walking(walk_settings, ws.lambda_min_n, params.gravity_mps2);
  walking.start(model, 0.0);
  TrotGait schedule(walk_settings.gait);
  schedule.start(0.0);
  bench::StateSequence states(q0);
  const VelocityCommand cmd{0.3, 0.0, 0.0, true};
  ContactInput contacts;
  WbcOutput out;
  VectorQ q;
  VectorV v;
  std::vector<double> solve_us, reference_us;
  int failures = 0;
  // Per HQP level over the timed ticks: how often phase B (the slack QP) ran, and the QP
  // iterations (0: the level's least-squares point already met every inequality).
  std::array<int, 3> slack_phases{}, qp_iterations{};
  const int ticks = 12000;  // 30 s of trot at 400 Hz
  for (int k = 0; k < ticks; ++k) {
    const double t = k / 400.0;
    states.next(q, v);
    model.update(q, v);
    std::array<bool, kNumLegs> sensed{};
    for (int leg = 0; leg < kNumLegs; ++leg) sensed[static_cast<size_t>(leg)] = !schedule.leg(leg, t).swing;
    const auto r0 = Clock::now();
    const WalkingOutput &w = walking.update(model, cmd, sensed, t);
    const auto r1 = Clock::now();
    contacts.in_contact = w.in_contact;
    contacts.max_normal_force_n = w.max_normal_force_n;
    contacts.contact_damping_per_s = w.contact_damping_per_s;
    const auto t0 = Clock::now();
    const bool ok = wbc.update(q, v, contacts, w.ref, out);
    const auto t1 = Clock::now();
    if (k < bench::kWarmupTicks) continue;
    failures += ok ? 0 : 1;
    reference_us.push_back(std::chrono::duration<double, std::micro>(r1 - r0).count());
    if (count_contacts(contacts.in_contact) == 2) {
      solve_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      for (int level = 0; level < wbc.hqp().num_levels(); ++level) {
        const HqpLevelReport &r = wbc.hqp().report(level);
        slack_phases[static_cast<size_t>(level)] += r.phase == HqpPhase::kSlack ? 1 : 0;
        qp_iterations[static_cast<size_t>(level)] += r.qp_iterations;
      }
    }
  }
  emit("wbc.walk_update_us_median", percentile(solve_us, 0.5), "us");
  emit("wbc.walk_update_us_p99", percentile(solve_us, 0.99), "us");
  emit("wbc.walk_update_ticks", static_cast<double>(solve_us.size()), "count");
  emit("wbc.walk_update_failures", failures, "count");
  const double timed = std::max<double>(1.0, static_cast<double>(solve_us.size()));
  for (size_t level = 0; level < slack_phases.size(); ++level) {
    const std::string prefix = "wbc.walk_level" + std::to_string(level);
    emit((prefix + "_slack_phase_share").c_str(), slack_phases[level] / timed, "ratio");
    emit((prefix + "_qp_iterations_mean").c_str(), qp_iterations[level] / timed, "count");
  }
  emit("wbc.walk_reference_us_median", percentile(reference_us, 0.5), "us");
  if (failures != 0) std::fprintf(stderr, "bench_walk: %d WBC ticks failed\n", failures);
  return failures == 0 ? 0 : 1;
}
