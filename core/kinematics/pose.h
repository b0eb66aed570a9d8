// Pose: what forward kinematics consumes: one local rotation per bone, and optionally each bone's
// translation and scale.
#pragma once

#include <span>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::kinematics {

struct Pose {
  // #bones rotations relative to rest, each acting in its bone's canonical frame
  // (R(xzx) of DESIGN §2, or an imported quaternion's matrix).
  std::vector<Mat3, Eigen::aligned_allocator<Mat3>> rotations;
  // Translation applied to every root bone after its rotation, rest-space units.
  Vec3 root_translation = Vec3::Zero();
  // #bones or empty (none): where each bone's tail moves in its canonical frame, rest-space
  // units, zero at rest (animation::VectorTrack).
  std::vector<Vec3> translations;
  // #bones or empty (none): each bone's scale along its scale axes (rig::Bone::scale_axes), one
  // at rest. In the canonical frame a bone's local motion is Tr(d) · R · K, K the scale matrix.
  std::vector<Vec3> scales;

  int size() const { return static_cast<int>(rotations.size()); }
};

// The rest pose of `bone_count` bones: identity rotations, no translation.
Pose RestPose(int bone_count);

// A pose from per-bone twist-bend-twist angles (#bones entries, degrees).
Pose PoseFromEulerAngles(std::span<const Vec3> xzx_degrees);

// K = Q · diag(scale) · Qᵀ: a scale along the axes `axes` (their rotation to the canonical
// frame), as a canonical-frame matrix.
Mat3 ScaleMatrix(const Quat& axes, const Vec3& scale);

// Bone i's local motion in its canonical frame, R_i · K_i (K_i the identity without scales).
Mat3 LocalLinear(const Pose& pose, const Quat& scale_axes, int i);

}  // namespace marionette::kinematics
