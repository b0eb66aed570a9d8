// Bending a straight hinge off its stop, for the fast IK solver.
//
// An elbow or knee at rest sits straight on its joint limit (θ2 = 0 with θ2 ∈ [0°, 150°]). When
// its handle's target comes closer to the limb's root than the tip is, the limb must fold, but to
// first order bending only swings the tip sideways: the gradient along the bend is zero and a
// gradient method holds the limb straight. So for each residual tip (a handle, or a pin whose
// limb the rest of the pose has pushed together), a hinge in its chain that is straight (θ2 = 0)
// on a stop (or, folding toward its preferred bend, not yet past straight) is bent so that the
// limb's reach equals the target's distance: with the hinge's
// parent joint o_p, its joint o_h and the tip x (posed space), a = |o_h − o_p|, b = |x − o_h|,
// d = |q − o_p|, the interior angle at o_h must become γ = acos((a² + b² − d²)/(2ab)); measured
// as the tip's signed angle about the hinge's bend axis, the bend is the shorter turn to ±γ in
// the hinge's direction (toward its preferred bend, rig::Bone::preferred_xzx, Maya's preferred
// angle; else into its range). Of the hinges that can, the one whose turn moves the tip least (a
// knee before the ankle below it). The bend grows continuously from 0 as the target moves
// inside the reach. Then the hinge's parent turns about its joint so the tip points at the
// target again: two-bone IK, and the tip lands on the target when the limits allow.
#pragma once

#include <utility>
#include <vector>

#include "core/base/math_types.h"
#include "core/ik/ik_problem.h"
#include "core/rig/skeleton.h"

namespace marionette::ik {

struct HingeFolds {
  Eigen::VectorXd theta;  // 3·#bones degrees: the start with the hinges folded and re-aimed
  // The folded bend channels (index into θ) and their fold direction (+1 or −1): the solve keeps
  // each at least as folded as in `theta`, so the gradient, which sees only the first-order
  // straightening, does not undo the fold within the solve.
  std::vector<std::pair<Eigen::Index, double>> held;
};

// The start θ (3·#bones, degrees; `transforms` its FK) with the hinges of the residual tips
// folded and re-aimed as above, clamped to [lower, upper] (the bounds of this solve, within the
// setup's limits: a drag's change cap makes the fold go on over the next frames).
HingeFolds FoldStraightHinges(const rig::Skeleton& skeleton, const IkSetup& setup,
                              const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                              const Eigen::VectorXd& theta, const AffineList& transforms);

}  // namespace marionette::ik
