// Bending a straight hinge off its stop, for the fast IK solver.
//
// An elbow or knee at rest sits straight on its joint limit (θ2 = 0 with θ2 ∈ [0°, 150°]). When
// its handle's target comes closer to the limb's root than the tip is, the limb must fold, but to
// first order bending only swings the tip sideways: the gradient along the bend is zero and a
// gradient method holds the limb straight. So for each residual tip (a handle, or a pin whose
// limb the rest of the pose has pushed together), the hinge in its chain whose bend sits on a
// stop and would move the tip the most (bend × its distance from the hinge) is bent by the angle
// that makes the limb's reach equal the target's distance (law of cosines on the hinge's parent
// joint o_p, the hinge's joint o_h and the handle's tip x, all posed space):
//   a = |o_h − o_p|, b = |x − o_h|, d = |q − o_p|,  interior angle γ = acos((a² + b² − d²)/(2ab)),
//   bend = γ_now − γ  (0 when d is at least the present reach |x − o_p|),
// so the bend grows continuously from 0 as the target moves inside the reach. A bone with a
// preferred pose (rig::Bone::preferred_xzx, Maya's preferred angle) moves toward it by that much
// of its bend; one without bends whichever way its limits allow that gives the lower energy.
#pragma once

#include <functional>

#include "core/base/math_types.h"
#include "core/ik/ik_problem.h"
#include "core/rig/skeleton.h"

namespace marionette::ik {

// θ (3·#bones, degrees; `transforms` its FK) with the straight hinges of the residual tips bent
// as above, clamped to [lower, upper] (the bounds of this solve, within the setup's limits).
// `energy` evaluates a candidate θ. Returns θ unchanged when no hinge needs bending.
Eigen::VectorXd BendStraightHinges(const rig::Skeleton& skeleton, const IkSetup& setup,
                                   const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                   const Eigen::VectorXd& theta, const AffineList& transforms,
                                   const std::function<double(const Eigen::VectorXd&)>& energy);

}  // namespace marionette::ik
