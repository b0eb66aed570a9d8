// Folding a straight hinge, for the fast IK solver (docs/IK.md, "Folding straight hinges").
//
// An elbow or knee at rest sits straight on its joint limit (θ2 = 0 with θ2 ∈ [0°, 150°]). When
// a target comes closer to the limb's root than its tip is, the limb must fold, but to first order
// bending only swings the tip sideways: the gradient along the bend is zero and a gradient method
// holds the limb straight. So for each residual tip (a handle, or a pin whose limb the rest of the
// pose has pushed together) whose target is inside the reach, a hinge of its chain that folds one
// way (toward the sign of its preferred bend, rig::Bone::preferred_xzx, Maya's preferred angle;
// else into its range from the stop it sits on) and that folding would first straighten (the
// tip's interior angle grows as it bends) is folded by two-bone IK. With the hinge's parent
// joint o_p, its joint o_h and the tip x (posed space), a = |o_h − o_p|, b = |x − o_h|,
// d = |q − o_p|, the interior angle at o_h must become γ = acos((a² + b² − d²)/(2ab)); measured as
// the tip's signed angle about the hinge's own bend axis, the fold is the shorter turn to ±γ in
// its direction, so a knee whose tip (the ball of the foot) sits in front of its line folds past
// straight. Of the hinges that can, the one whose turn moves the tip least (the knee before the
// ankle below it). Then the hinge's parent turns about its joint so the tip points at the target
// again: the tip lands on the target when the limits allow. The fold grows continuously from 0 as
// the target moves inside the reach.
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
