// One bone of a skeleton, in the lecture's convention (DESIGN §2).
//
// In its canonical frame a bone's tail is at the origin and its tip at (length, 0, 0).
// rest_T maps the canonical frame to rest-pose space (rigid, 3x4 part used).
#pragma once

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
};

}  // namespace marionette::rig
