#include "core/kinematics/forward_kinematics_f.h"

#include <cassert>

namespace marionette::kinematics {
namespace {

// r with its translation column cleared (a rotation as given may carry anything there).
AffineF LinearPart(const AffineF& r) {
  return AffineF{r.lo,
                 __builtin_shufflevector(r.hi, AffineF::kIdentityHi, 0, 1, 2, 3, 12, 13, 14, 15)};
}

}  // namespace

SkeletonF SkeletonF::From(const rig::Skeleton& skeleton) {
  SkeletonF s;
  for (int i = 0; i < skeleton.size(); ++i) {
    s.parents.push_back(skeleton.bone(i).parent);
    s.rest.push_back(Columns(AffineF::FromAffine(skeleton.bone(i).rest_T)));
    s.rest_inverse.push_back(Spread(AffineF::FromAffine(skeleton.rest_inverse(i))));
  }
  return s;
}

void ForwardKinematicsF(const SkeletonF& skeleton, std::span<const AffineF> rotations,
                        const Vec3& root_translation, AffineFList* transforms) {
  assert(static_cast<int>(rotations.size()) == skeleton.size() && "one rotation per bone");
  const size_t n = skeleton.parents.size();
  transforms->resize(n);
  const Float8 shift = {0,
                        0,
                        0,
                        0,
                        static_cast<float>(root_translation.x()),
                        static_cast<float>(root_translation.y()),
                        static_cast<float>(root_translation.z()),
                        0};
  for (size_t i = 0; i < n; ++i) {
    // rest_T_i · R_i · rest_T_i⁻¹ (rest space -> rest space, rotating about the bone's tail).
    const AffineF local =
        Multiply(Columns(Multiply(skeleton.rest[i], Spread(LinearPart(rotations[i])))),
                 skeleton.rest_inverse[i]);
    const int parent = skeleton.parents[i];
    AffineF& t = (*transforms)[i];
    if (parent >= 0) {
      t = (*transforms)[static_cast<size_t>(parent)] * local;
    } else {
      t = AffineF{local.lo, local.hi + shift};
    }
  }
}

void RotationsF(const Pose& pose, AffineFList* rotations) {
  rotations->resize(pose.rotations.size());
  for (size_t i = 0; i < pose.rotations.size(); ++i) {
    Affine r = Affine::Identity();
    r.linear() = pose.rotations[i];
    (*rotations)[i] = AffineF::FromAffine(r);
  }
}

}  // namespace marionette::kinematics
