// Bone tips in posed space (DESIGN §2): tip_i = T_i · rest_T_i · (ℓ_i, 0, 0).
#pragma once

#include <vector>

#include "core/base/math_types.h"
#include "core/rig/skeleton.h"

namespace marionette::kinematics {

// Input: `transforms` from ForwardKinematics (#bones, rest -> posed space).
// Output: #bones tip positions, posed space.
std::vector<Vec3> TransformedTips(const rig::Skeleton& skeleton, const AffineList& transforms);

// The tail (joint) of each bone in posed space: T_i · rest_T_i · (0, 0, 0).
std::vector<Vec3> TransformedTails(const rig::Skeleton& skeleton, const AffineList& transforms);

}  // namespace marionette::kinematics
