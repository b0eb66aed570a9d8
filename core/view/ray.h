// A ray in world space (the rig's rest/posed space, metres): the points origin + t · direction
// for t ≥ 0.
#pragma once

#include "core/base/math_types.h"

namespace marionette::view {

struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = -Vec3::UnitZ();  // unit length

  // The point at distance t (metres) along the ray.
  Vec3 At(double t) const { return origin + t * direction; }
};

}  // namespace marionette::view
