#include "core/kinematics/transformed_tips.h"

#include <cassert>

namespace marionette::kinematics {

std::vector<Vec3> TransformedTips(const rig::Skeleton& skeleton, const AffineList& transforms) {
  assert(static_cast<int>(transforms.size()) == skeleton.size());
  std::vector<Vec3> tips;
  tips.reserve(transforms.size());
  for (int i = 0; i < skeleton.size(); ++i) {
    const rig::Bone& bone = skeleton.bone(i);
    tips.push_back(transforms[static_cast<size_t>(i)] * (bone.rest_T * Vec3(bone.length, 0, 0)));
  }
  return tips;
}

std::vector<Vec3> TransformedTails(const rig::Skeleton& skeleton, const AffineList& transforms) {
  assert(static_cast<int>(transforms.size()) == skeleton.size());
  std::vector<Vec3> tails;
  tails.reserve(transforms.size());
  for (int i = 0; i < skeleton.size(); ++i) {
    tails.push_back(transforms[static_cast<size_t>(i)] * skeleton.bone(i).rest_T.translation());
  }
  return tails;
}

}  // namespace marionette::kinematics
