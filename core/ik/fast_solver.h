// The interactive IK solver: damped least squares (Levenberg–Marquardt in the dual form) on the
// analytic Jacobian, with exact joint-limit handling, stiffness, least change and planted pins,
// for dragging at 60 Hz. The method: docs/IK.md.
//
// Each iteration, with r the weighted residual (tips: W^½ (x − q); held rotations: see
// held_rotations.h) and J its analytic Jacobian over the free channels (radians; channels at a
// limit that the gradient pushes outward are held), in the stiffness metric M = diag(1 − s):
//   J̃ = J M,   δ = −M J̃ᵀ (J̃ J̃ᵀ + λ² I)⁻¹ r,
// and after convergence least-change steps δ = M P z̃, z̃ = −β M⁻¹ (θ − θ_ref), with
// P = I − J̃ᵀ (J̃ J̃ᵀ + λ² I)⁻¹ J̃ the projector onto what leaves the residual unchanged to first
// order: among the poses that reach the targets the solve drifts toward the one closest to the
// reference pose.
// The step is scaled so no channel moves more than max_step_degrees, clamped to the limits, and
// accepted only if the energy decreases (then λ shrinks), otherwise λ grows and it is retried.
// The twist-bend-twist parametrisation has a zero gradient out of a bone's bend plane when its
// bend θ2 is 0 (θ1 and θ3 then turn about the same axis). Before each Jacobian such a bone's
// twist is re-split, θ3 = φ, θ1 = (θ1 + θ3) − φ (the same rotation), with φ turning the bend plane
// toward the residual, so the bend can swing the tip anywhere its limits allow. Before the
// descent, straight hinges are folded by two-bone IK where a target lies inside the limb's reach
// (straight_hinges.h), and the solve keeps them folded. Channels are freed in stages of
// increasing stiffness: a stiffer channel moves only when the softer ones cannot reach.
#pragma once

#include <vector>

#include "core/ik/ik_problem.h"
#include "core/ik/ik_result.h"

namespace marionette::ik {

struct FastSolverOptions {
  int max_iterations = 100;
  double max_microseconds = 0.0;   // wall-time budget; 0 = none
  double tolerance = -1.0;         // converged when every residual tip is this close (rig
                                   // units); < 0 = 1e-6 × the skeleton's rest size
  double max_step_degrees = 30.0;  // largest change of one channel in one iteration
  // Largest change of any channel over the whole solve, degrees (0 = none): an editor drag caps
  // what one frame may do, so the limb never jumps while the target moves a little, and the solve
  // goes on over the next frames.
  double max_change_degrees = 0.0;
  // When the descent stalls short of the targets (a local minimum, usually against a limit),
  // it is restarted from up to this many deterministic in-limit poses and the best result is
  // kept. Interactive drags pass 0 so successive frames stay continuous.
  int max_restarts = 16;
  // A capped solve (max_change_degrees > 0) that ends short of the targets, usually a drag held
  // against a stop in a basin that cannot reach, solves again without the cap and with this many
  // restarts; when that reaches, the result moves straight toward it by at most
  // max_change_degrees, so over the next calls the limb slides into a pose that reaches instead
  // of staying short. 0 turns it off.
  int reach_search_restarts = 4;
  // Least change: once every residual is within the tolerance, up to max_settle_iterations
  // steps that move β = least_change_rate of the way back toward the reference pose in the
  // stiffness metric, projected so the residual is unchanged to first order, each kept only if
  // every residual stays within the tolerance (they stop once the pose moves by less than
  // 1e-3°). 0 turns least change off. (Taken during the descent too, the pull slowed it 3 to 5
  // times on the seed rigs.)
  double least_change_rate = 0.3;
  int max_settle_iterations = 4;
};

// Solves from `start` (#bones xzx degrees, the warm start). `iterations` in the result counts
// every iteration of every restart. The problem must pass ValidateIkProblem. The result's angles
// are always within the limits (and within max_change_degrees of `start`) and finite, and its
// energy is E at them. A result short of the targets has no higher E than `start`, except a
// capped drag's slide toward a pose that reaches (reach_search_restarts).
IkResult SolveFast(const rig::Skeleton& skeleton, const IkProblem& problem,
                   const std::vector<Vec3>& start, const FastSolverOptions& options = {});

}  // namespace marionette::ik
