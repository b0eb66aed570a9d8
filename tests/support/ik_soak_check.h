// One solve of the IK soak (docs/RELIABILITY.md, "IK soak") and the checks on its result.
//
// Checks, all exact unless stated:
// - every result angle is finite;
// - every result angle lies within [xzx_min, xzx_max] (degrees, no tolerance); locked bones keep
//   their start angles bit for bit; with a change cap every channel is within
//   max_change_degrees of the start (to 1e-9 degrees: the solver's bound start ± cap is itself
//   rounded);
// - E(result) ≤ E(start), compared exactly, where E is what the solver minimises for the problem
//   resolved at the start pose (ik::ResolveIkProblem): Σ w‖x − q‖² over the residual tips (rig
//   units²) plus, for the fast solver, the held rotations' squared residuals. Both sides are
//   computed by the same library functions the solver evaluates poses with, and the solver
//   accepts a pose only when it lowers E, so no rounding tolerance is needed. One exception: a
//   result within the solver's tolerance τ of every target may lie above a start that was
//   closer still (least change trades E within τ for a pose nearer the reference, docs/IK.md);
//   such a result passes when E(result) ≤ (Σ w + #held rotations) · τ² · (1 + 1e-12), the most
//   E can be with every residual within τ (the factor covers rounding of ‖·‖² against ‖·‖), and
//   is counted as a rise within the tolerance;
// - the result's reported energy is E(result) (relative 1e-12);
// - time: the solve's wall time and this thread's CPU time are measured around the call, in
//   microseconds; the tally (ik_soak_tally.h) judges them against the budget. A solve whose CPU
//   time ran past its budget by more than a given slack is solved again, up to three times in
//   all, and keeps the least CPU time: the problem is deterministic, so a solver that really
//   overruns does so every time, while a virtual machine's host may stop the core (and go on
//   counting the thread's CPU time) at random.
#pragma once

#include <cstdint>
#include <string>

#include "core/ik/ik_result.h"
#include "core/ik/seed_solver.h"
#include "tests/support/random_ik_problem.h"

namespace marionette::testing {

struct IkSoakOutcome {
  std::uint64_t index = 0;  // RandomIkProblem::index
  int bones = 0;
  ik::StopReason stop_reason = ik::StopReason::kBudget;
  double start_energy = 0;            // E at the start pose, rig units²
  double result_energy = 0;           // E at the result
  double wall_microseconds = 0;       // wall time of the solve call
  double cpu_microseconds = 0;        // this thread's CPU time during the call
  double least_cpu_microseconds = 0;  // the least CPU time over the timing attempts
  int timing_attempts = 1;            // solves timed: 1, or up to 3 when the first overran
  double budget_microseconds = 0;     // the solve's max_microseconds; 0 = none
  int non_finite = 0;                 // result angles that are NaN or infinite
  int limit_violations = 0;           // out of limits, moved while locked, or beyond the change cap
  bool energy_increased = false;      // E(result) > E(start), beyond the exception above
  bool rose_within_tolerance = false;  // E(result) > E(start) under the exception above
  bool energy_misreported = false;     // IkResult::energy is not E(result)
  std::string failure;                 // the first failed check in words; empty when all passed
};

// Solves p with ik::SolveFast and p.options, and checks the result; re-times it as above when
// its CPU time ran more than `retime_above_microseconds` past its budget.
IkSoakOutcome SoakFastSolver(const RandomIkProblem& p, double retime_above_microseconds);

// Solves p with ik::SolveSeed and `options` (the seed solver has no time budget), and checks it.
IkSoakOutcome SoakSeedSolver(const RandomIkProblem& p, const ik::SeedSolverOptions& options);

}  // namespace marionette::testing
