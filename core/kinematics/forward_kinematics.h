// Forward kinematics (DESIGN §2): T_i = T_parent(i) · rest_T_i · R_i · rest_T_i⁻¹, and for a
// pose with translations d_i and scales K_i (kinematics::Pose)
// T_i = T_parent(i) · rest_T_i · [R_i · K_i | d_i] · rest_T_i⁻¹.
//
// T_i maps rest-pose space to posed space; all T_i are identity in the rest pose. Roots have an
// identity parent and additionally get the pose's root translation (applied last).
#pragma once

#include <span>

#include "core/base/math_types.h"
#include "core/kinematics/pose.h"
#include "core/rig/skeleton.h"

namespace marionette::kinematics {

// Input: `skeleton` (parent-before-child), `pose` with skeleton.size() rotations.
// Output: *transforms resized to #bones, T_i as above (rest space -> posed space).
void ForwardKinematics(const rig::Skeleton& skeleton, const Pose& pose, AffineList* transforms);

// The same transforms (#bones, rest space -> posed space) for per-bone twist-bend-twist angles
// (#bones entries, degrees) and a root translation (rest-space units).
AffineList PosedTransforms(const rig::Skeleton& skeleton, std::span<const Vec3> xzx_degrees,
                           const Vec3& root_translation = Vec3::Zero());

}  // namespace marionette::kinematics
