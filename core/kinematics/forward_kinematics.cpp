#include "core/kinematics/forward_kinematics.h"

#include <cassert>

namespace marionette::kinematics {

void ForwardKinematics(const rig::Skeleton& skeleton, const Pose& pose, AffineList* transforms) {
  assert(pose.size() == skeleton.size() && "one rotation per bone");
  const int n = skeleton.size();
  transforms->resize(static_cast<size_t>(n));
  Eigen::Matrix4d rotation = Eigen::Matrix4d::Identity();
  for (int i = 0; i < n; ++i) {
    const rig::Bone& bone = skeleton.bone(i);
    rotation.topLeftCorner<3, 3>() = pose.rotations[static_cast<size_t>(i)];
    // 4x4 products (bottom row stays exactly 0 0 0 1) vectorise better than 3x3 + translation.
    const Eigen::Matrix4d local =
        bone.rest_T.matrix() * rotation * skeleton.rest_inverse(i).matrix();
    Affine& t = (*transforms)[static_cast<size_t>(i)];
    if (bone.parent >= 0) {
      t.matrix().noalias() = (*transforms)[static_cast<size_t>(bone.parent)].matrix() * local;
    } else {
      t.matrix() = local;
      t.translation() += pose.root_translation;
    }
  }
}

}  // namespace marionette::kinematics
