// The lecture's IK solver, kept exactly as the baseline (DESIGN §2): projected gradient descent
// on E(θ) with a finite-difference Jacobian and a halving line search.
//
//   repeat: g = Jᵀ · 2 W (x − q), J by forward differences (h = 1e-7 degrees);
//           σ = σ_max; while E(proj(θ − σ g)) ≥ E(θ): σ = σ / 2;  θ = proj(θ − σ g)
//   proj = clamp each channel to [xzx_min, xzx_max].
// Our guard (the lecture has none): the line search gives up when σ falls below σ_min or the
// projected step no longer changes θ, and the loop stops after max_iterations.
#pragma once

#include <vector>

#include "core/ik/ik_problem.h"
#include "core/ik/ik_result.h"

namespace marionette::ik {

struct SeedSolverOptions {
  int max_iterations = 100;
  double sigma_max = 10000.0;  // first step length tried, degrees² per energy unit
  double sigma_min = 1e-30;    // line search gives up below this
  double fd_step = 1e-7;       // forward-difference step, degrees
  double tolerance = 0.0;      // converged when every residual tip is this close (rig units)
};

// Solves from `start` (#bones xzx degrees). The problem must pass ValidateIkProblem.
IkResult SolveSeed(const rig::Skeleton& skeleton, const IkProblem& problem,
                   const std::vector<Vec3>& start, const SeedSolverOptions& options = {});

}  // namespace marionette::ik
