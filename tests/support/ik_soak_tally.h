// What the IK soak counts over many solves (docs/RELIABILITY.md, "IK soak"), and its report.
//
// Time is judged against each solve's budget B (FastSolverOptions::max_microseconds) with a
// slack S, microseconds: the solver reads the wall clock between iterations, so it may finish
// the iteration it is in (and build its result) after B runs out. A solve is over budget when
// its wall time exceeds B + S; that also counts time the thread was not running (another
// process on the core), so the pass criterion uses this thread's CPU time, which a busy machine
// does not inflate, taken as the least of up to three timings when the first exceeds B + S
// (ik_soak_check.h): least CPU time ≤ B + S for every solve. Solves without a budget are not
// judged.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "tests/support/ik_soak_check.h"

namespace marionette::testing {

struct IkSoakTally {
  double slack_microseconds = 0;  // S above
  long problems = 0;
  long non_finite = 0;         // solves with some non-finite angle
  long limit_violations = 0;   // solves with some angle out of limits, locked or cap broken
  long energy_increases = 0;   // solves with E(result) > E(start) (ik_soak_check.h)
  long energy_misreports = 0;  // solves whose IkResult::energy is not E(result)
  // Solves with E(result) > E(start) and every residual within the tolerance (ik_soak_check.h).
  long rises_within_tolerance = 0;
  long over_budget_wall = 0;            // wall time > B + S
  long over_budget_cpu = 0;             // CPU time of the first timing > B + S
  long over_budget_cpu_every_time = 0;  // least CPU time > B + S: the pass criterion
  // max(wall − B) and max(CPU − B) over the budgeted solves, microseconds (−∞: none).
  double max_overshoot_wall = -std::numeric_limits<double>::infinity();
  double max_overshoot_cpu = -std::numeric_limits<double>::infinity();
  double max_overshoot_least_cpu = -std::numeric_limits<double>::infinity();  // least CPU − B
  std::uint64_t worst_wall_index = 0;     // the problem with max_overshoot_wall
  std::uint64_t worst_cpu_index = 0;      // the problem with max_overshoot_cpu
  std::array<long, 4> stop_reasons = {};  // by ik::StopReason
  std::vector<double> wall_microseconds;  // #problems, in the order added
  std::vector<double> cpu_overshoots;     // CPU − B of each budgeted solve, microseconds
  // The first kMaxFailures failed solves (a failed check, or least CPU time over B + S), each as
  // DescribeRandomIkProblem's line and what failed.
  std::vector<std::string> failures;

  static constexpr size_t kMaxFailures = 20;

  void Add(const RandomIkProblem& problem, const IkSoakOutcome& outcome);
  void Merge(const IkSoakTally& other);

  // The sum of the solves' wall times, seconds.
  double SolveSeconds() const;

  // The q-quantile (0 ≤ q ≤ 1, nearest rank) of `values`; 0 if there are none.
  static double Quantile(std::vector<double> values, double q);

  // Every count above, one "name: value" per line, after `title`; `seconds` is the whole run's
  // wall time.
  void Print(std::FILE* out, const std::string& title, double seconds) const;
};

}  // namespace marionette::testing
