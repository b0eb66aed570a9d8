// The rotations that planted pins hold, as residual rows of the fast solver (IkSetup::oriented).
//
// For held bone k with posed rotation R_k(θ) (the linear part of T_k) and held rotation R̂_k:
//   r_k = s_k · log(R_k R̂_kᵀ)         3 rows: the rotation vector (posed space) times the lever s_k
//   ∂r_k/∂θ_c = s_k · axis_c · π/180    for the channels of the bone and its ancestors (per degree)
// The Jacobian is exact at r_k = 0, where the solve converges. The lever turns an angle into a
// distance (rig units), so a held rotation weighs like a tip: an error of ε radians counts as a
// tip s_k·ε away, and the tolerance on tips applies to it too.
#pragma once

#include <span>
#include <vector>

#include "core/base/math_types.h"
#include "core/ik/ik_problem.h"
#include "core/rig/skeleton.h"

namespace marionette::ik {

// s_k: the bone's length, at least a tenth of the skeleton's rest size, so every point of the
// bone and of a short child (a toe) stays within the tolerance when the residual does.
double HeldRotationLever(const rig::Skeleton& skeleton, int bone);

// r (3·#held) at the bone transforms `transforms` (#bones, FK of the pose being evaluated).
Eigen::VectorXd HeldRotationResiduals(const rig::Skeleton& skeleton, const IkSetup& setup,
                                      const AffineList& transforms);

// The rows of ∂r/∂θ (3·#held by 3·#bones, per degree) at `xzx_degrees` with its transforms.
Eigen::MatrixXd HeldRotationJacobian(const rig::Skeleton& skeleton, const IkSetup& setup,
                                     std::span<const Vec3> xzx_degrees,
                                     const AffineList& transforms);

}  // namespace marionette::ik
