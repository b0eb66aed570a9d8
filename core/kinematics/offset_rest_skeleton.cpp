#include "core/kinematics/offset_rest_skeleton.h"

#include <cassert>
#include <vector>

#include "core/kinematics/forward_kinematics.h"

namespace marionette::kinematics {

rig::Skeleton OffsetRestSkeleton(const rig::Skeleton& skeleton, const Vec3& root_translation,
                                 std::span<const Vec3> translations) {
  Pose pose = RestPose(skeleton.size());
  pose.root_translation = root_translation;
  pose.translations.assign(translations.begin(), translations.end());
  AffineList moved;
  ForwardKinematics(skeleton, pose, &moved);
  std::vector<rig::Bone> bones(skeleton.bones().begin(), skeleton.bones().end());
  for (size_t i = 0; i < bones.size(); ++i) {
    bones[i].rest_T.translation() += moved[i].translation();  // P_i is a pure translation
  }
  Result<rig::Skeleton> out = rig::Skeleton::Create(std::move(bones), "");
  assert(out.ok() && "translating rigid rest transforms keeps a skeleton valid");
  return std::move(out).value();
}

}  // namespace marionette::kinematics
