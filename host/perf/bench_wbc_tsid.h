// TSID (Del Prete et al., the weighted-QP whole-body controller) solving bench_wbc's standing
// problem, for the solver-choice comparison in host/README.md. Kept in its own translation
// unit: it pulls in Pinocchio and TSID headers (about a minute to compile).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "wbc_bench_scenario.h"

namespace sf::host::bench {

struct TsidQpSize {
  int variables = 0, equalities = 0, inequalities = 0;
};

struct TsidRun {
  std::vector<double> tick_us;           // computeProblemData + solve, per timed tick
  int failures = 0;                      // ticks not optimal or with implausible forces
  double max_balance_error_rel = 0;      // max |sum f - m (a_com - g)| / (m g), all ticks
  double max_weight_deviation_rel = 0;   // max |sum f_z - m g| / (m g), all ticks
  double rest_weight_deviation_rel = 0;  // the same at rest in the nominal stance
  TsidQpSize qp;                         // the one weighted QP TSID solves per tick
  std::string first_failure;             // what went wrong first (empty if nothing)
  int ticks_stepped = 0;                 // states solved so far, warm-up included
};

// Steps TSID through the states of StateSequence(sc.q0), like bench_wbc steps our WBC, so
// the two can be interleaved in blocks and see the same machine load. The RobotWrapper is
// built on build_pinocchio_robot(params): the same URDF, free-flyer, foot modules and
// <LEG>_ANKLE contact points as RobotModel.
class TsidBench {
 public:
  // Sets the problem up, checks the solve at rest (weight carried) and runs the untimed
  // kWarmupTicks.
  TsidBench(const RobotParams &params, const WbcSettings &settings, const Scenario &sc);
  ~TsidBench();
  TsidBench(const TsidBench &) = delete;
  TsidBench &operator=(const TsidBench &) = delete;

  // The next `ticks` states of the sequence, each timed and checked.
  void run(int ticks);
  const TsidRun &result() const { return run_; }

 private:
  struct Problem;
  bool tick(bool timed);

  std::unique_ptr<Problem> p_;
  StateSequence states_;
  TsidRun run_;
};

}  // namespace sf::host::bench
