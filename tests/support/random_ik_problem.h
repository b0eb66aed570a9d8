// Random IK problems for the IK soak (docs/RELIABILITY.md, "IK soak"), deterministic per index:
// the same index gives the same skeleton, problem, start pose and solver options on every run
// and every machine (std::mt19937_64 seeded from the index; doubles taken from its raw bits).
//
// Skeletons: 1 to 200 bones (log-uniform count), random trees of chains and branches with a few
// extra roots; rest transforms with uniformly random rotations; tails at the parent's tip or
// off it; lengths log-uniform in [0.02, 1] × a rig scale log-uniform in [0.01, 100] (rig units),
// and 1 bone in 10 of length exactly 0. Limits per channel (degrees): free (±180), wide (around
// 0), narrow (under 2° wide), equal (min = max), one-sided hinges ([0, 150] or [−150, 0]), away
// from 0, huge (±1e5), locked at 0; some rigs have chains whose every channel is locked, some are
// locked entirely; some have stiffness in [0, 1] and preferred bends.
// Problems: 1 to 8 handles (the same bone may get two), 0 to 3 pins (half of them planted:
// rotation held), chain lengths 0 (to the root) to 6, weights 1, random in [0, 3] or 0, a few
// locked bones, sometimes a pin pose or a reference pose (the latter possibly outside the limits).
// Start poses (#bones xzx degrees) lie within the limits: rest clamped into them, or random
// per channel (uniform in the limits capped to ±180, rest, or exactly on a limit).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/ik/fast_solver.h"
#include "core/ik/ik_problem.h"
#include "core/rig/skeleton.h"

namespace marionette::testing {

// Where a handle's target is put, from the start pose (posed space).
enum class TargetKind {
  kReachable,   // the handle bone's tip in another random in-limit pose
  kCoincident,  // exactly the handle bone's tip at the start
  kAtRoot,      // the joint (tail) of the root of the handle bone's tree
  kFar,         // 1e6 rig sizes from that root (1 in 4 farther: up to 1e300, or infinite)
  kDenormal,    // the start tip (or the root's joint) plus an offset of 1e-320 to 1e-308 per axis
};

// "reachable", "coincident", "root", "far", "denormal".
std::string_view TargetKindName(TargetKind kind);

struct RandomIkProblem {
  std::uint64_t index = 0;
  rig::Skeleton skeleton;
  ik::IkProblem problem;                 // passes ik::ValidateIkProblem
  std::vector<TargetKind> target_kinds;  // #handles
  std::vector<Vec3> start;               // #bones xzx degrees, within the limits
  // max_microseconds = the budget given to MakeRandomIkProblem; 1 in 5 problems without restarts
  // (like an editor drag frame), half of those also with a 10° change cap (max_change_degrees)
  // and no reach search.
  ik::FastSolverOptions options;
};

// Problem number `index` of the soak, with `budget_microseconds` as the fast solver's wall-time
// budget (FastSolverOptions::max_microseconds).
RandomIkProblem MakeRandomIkProblem(std::uint64_t index, double budget_microseconds);

// One line that names the problem: "problem 1234: 57 bones, handles far coincident, 1 pin,
// 2 locked, restarts 16".
std::string DescribeRandomIkProblem(const RandomIkProblem& p);

}  // namespace marionette::testing
