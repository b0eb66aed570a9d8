// The default character's body as an implicit surface: a smooth union of tapered capsules laid
// along the humanoid skeleton (HumanoidSkeleton), in rest space (metres).
#pragma once

#include <vector>

#include "core/base/math_types.h"
#include "core/rig/skeleton.h"

namespace marionette::character {

// A tapered capsule: the points within radius(t) of the segment a-b, radius linear in t ∈ [0, 1].
struct Capsule {
  Vec3 a, b;  // segment ends, rest space
  double radius_a, radius_b;
  double blend;  // smooth-union radius with the parts before it (0 = hard union)

  // Approximately signed distance of p: |p − c(t)| − radius(t) at the nearest segment point c(t).
  double Distance(const Vec3& p) const;
};

class BodyShape {
 public:
  // The parts of the body for `skeleton` (HumanoidSkeleton's bone names are required).
  explicit BodyShape(const rig::Skeleton& skeleton);

  // Negative inside the body, positive outside, 0 on the skin; about a distance near the skin.
  // Exactly mirror symmetric: Field(x, y, z) == Field(−x, y, z) bitwise.
  double Field(const Vec3& p) const;
  // ∇Field at p by central differences (step 1e-6 m).
  Vec3 Gradient(const Vec3& p) const;

  // An axis-aligned box holding the whole body: min and max corners, rest space.
  Vec3 BoxMin() const;
  Vec3 BoxMax() const;

  // Centre parts are symmetric themselves; each left part also stands for its mirror image.
  const std::vector<Capsule>& centre_parts() const { return centre_parts_; }
  const std::vector<Capsule>& left_parts() const { return left_parts_; }

 private:
  std::vector<Capsule> centre_parts_;
  std::vector<Capsule> left_parts_;
};

}  // namespace marionette::character
