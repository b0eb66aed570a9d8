// A bone from two rest-space points, with its canonical frame (bone.h) built to bend one way.
#pragma once

#include <string>

#include "core/base/math_types.h"
#include "core/rig/bone.h"

namespace marionette::rig {

// The bone from `tail` to `tip` (rest space, rig units; tip ≠ tail): canonical x along
// tip − tail, canonical y the part of `bend_toward` perpendicular to x (so a positive bend θ2
// swings the tip that way; `bend_toward` must not be parallel to the bone), z = x × y.
// Limits are 0 (locked) and there is no weight column; callers set them.
Bone MakeBone(const std::string& name, int parent, const Vec3& tail, const Vec3& tip,
              const Vec3& bend_toward);

}  // namespace marionette::rig
