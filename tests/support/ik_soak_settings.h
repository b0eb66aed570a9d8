// The IK soak's settings, shared by the CI test (tests/core/ik/ik_soak_test.cpp) and the soak
// program (tests/soak/ik_soak.cpp), so both solve the same problems the same way
// (docs/RELIABILITY.md, "IK soak").
#pragma once

#include <cstdint>

#include "core/ik/seed_solver.h"

namespace marionette::testing {

// The fast solver's wall-time budget for every soak problem (FastSolverOptions::max_microseconds):
// a few iterations of the largest rigs, a few dozen of the small ones. It bounds what the soak
// costs: most problems that cannot reach their targets restart until the budget runs out.
inline constexpr double kIkSoakBudgetMicroseconds = 300.0;

// How far past its budget a solve's CPU time may run (ik_soak_tally.h). The solver reads the
// clock between iterations, and one iteration of the largest soak problems (about 170 to 200
// bones, 11 residual tips, 12 damping retries) measured up to about 400 µs on an idle core; the
// slack allows five times that, for a core shared with another hardware thread.
inline constexpr double kIkSoakSlackMicroseconds = 2000.0;

// The seed (lecture) solver runs on every kIkSoakSeedEvery-th problem with at most
// kIkSoakSeedMaxBones bones, with kIkSoakSeedIterations iterations: its finite-difference
// Jacobian costs 3·#bones forward kinematics per iteration and it has no time budget.
inline constexpr std::uint64_t kIkSoakSeedEvery = 100;
inline constexpr int kIkSoakSeedMaxBones = 50;
inline constexpr int kIkSoakSeedIterations = 20;

inline bool IkSoakRunsSeedSolver(std::uint64_t index, int bones) {
  return index % kIkSoakSeedEvery == 0 && bones <= kIkSoakSeedMaxBones;
}

inline ik::SeedSolverOptions IkSoakSeedOptions() {
  ik::SeedSolverOptions options;
  options.max_iterations = kIkSoakSeedIterations;
  return options;
}

}  // namespace marionette::testing
