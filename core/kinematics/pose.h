// Pose: what forward kinematics consumes, one local rotation per bone.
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

  int size() const { return static_cast<int>(rotations.size()); }
};

// The rest pose of `bone_count` bones: identity rotations, no translation.
Pose RestPose(int bone_count);

// A pose from per-bone twist-bend-twist angles (#bones entries, degrees).
Pose PoseFromEulerAngles(std::span<const Vec3> xzx_degrees);

}  // namespace marionette::kinematics
