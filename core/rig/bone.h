// One bone of a skeleton, in the lecture's convention (DESIGN §2).
//
// In its canonical frame a bone's tail is at the origin and its tip at (length, 0, 0).
// rest_T maps the canonical frame to rest-pose space (rigid, 3x4 part used).
#pragma once

#include <optional>
#include <string>

#include "core/base/math_types.h"

namespace marionette::rig {

struct Bone {
  std::string name;                    // unique within the skeleton; seed rigs get "bone_<index>"
  int parent = -1;                     // index of the parent bone, -1 for a root
  Affine rest_T = Affine::Identity();  // canonical frame -> rest space
  double length = 0.0;                 // rest length of the bone along its canonical x axis
  Vec3 xzx_min = Vec3::Zero();         // twist-bend-twist lower limits, degrees
  Vec3 xzx_max = Vec3::Zero();         // upper limits, degrees; min == max == 0 locks the channel
  int weight_column = -1;              // column of the rig's weight matrix, -1 = no skin weights
  // How reluctantly the fast IK solver moves each channel (θ1, θ2, θ3), each in [0, 1] (Blender's
  // IK stiffness): 0 moves freely, 1 never moves. Seed rigs have 0.
  Vec3 stiffness = Vec3::Zero();
  // Maya's preferred angle: the xzx pose (degrees) a straight hinge at its stop bends toward
  // when IK must shorten the limb. None: it bends the way that lowers the error.
  std::optional<Vec3> preferred_xzx;
  // The axes a scale track scales along (animation::VectorTrack), as the rotation from them to
  // the canonical frame: scale s acts as K = Q · diag(s) · Qᵀ with Q this rotation's matrix.
  // The identity for the lecture's rigs; imported bones keep their node's axes (gltf_rig.h).
  Quat scale_axes = Quat::Identity();
};

}  // namespace marionette::rig
