// The interactive IK solver: damped least squares (Levenberg–Marquardt in the dual form) on the
// analytic Jacobian, with exact joint-limit handling, for dragging at 60 Hz.
//
// Each iteration, with r = W^½ (x − q) over the residual tips and J the analytic Jacobian of the
// free channels (radians; channels at a limit that the gradient pushes outward are held):
//   δ = −Jᵀ (J Jᵀ + λ² I)⁻¹ r,   scaled so no channel moves more than max_step_degrees,
//   θ' = clamp(θ + δ) to the limits; accepted only if E(θ') < E(θ) (then λ shrinks), otherwise λ
//   grows and the step is retried. The energy therefore never increases.
// The twist-bend-twist parametrisation has a zero gradient out of a bone's bend plane when its
// bend θ2 is 0 (θ1 and θ3 then turn about the same axis). Before each Jacobian such a bone's
// twist is re-split, θ3 = φ, θ1 = (θ1 + θ3) − φ (the same rotation), with φ turning the bend plane
// toward the residual, so the bend can swing the tip anywhere its limits allow.
#pragma once

#include <vector>

#include "core/ik/ik_problem.h"
#include "core/ik/ik_result.h"

namespace marionette::ik {

struct FastSolverOptions {
  int max_iterations = 50;
  double max_microseconds = 0.0;   // wall-time budget; 0 = none
  double tolerance = -1.0;         // converged when every residual tip is this close (rig
                                   // units); < 0 = 1e-6 × the skeleton's rest size
  double max_step_degrees = 30.0;  // largest change of one channel in one iteration
  // When the descent stalls short of the targets (a local minimum, usually against a limit),
  // it is restarted from up to this many deterministic in-limit poses and the best result is
  // kept. Interactive drags pass 0 so successive frames stay continuous.
  int max_restarts = 16;
};

// Solves from `start` (#bones xzx degrees, the warm start). `iterations` in the result counts
// every iteration of every restart. The problem must pass
// ValidateIkProblem. The result's angles are always within the limits and finite.
IkResult SolveFast(const rig::Skeleton& skeleton, const IkProblem& problem,
                   const std::vector<Vec3>& start, const FastSolverOptions& options = {});

}  // namespace marionette::ik
