#include "tests/support/rig_builders.h"

#include <cassert>
#include <numbers>

namespace marionette::testing {

rig::Bone MakeBone(int parent, const Vec3& tail, double length, const Mat3& rotation) {
  rig::Bone bone;
  bone.parent = parent;
  bone.rest_T = Affine::Identity();
  bone.rest_T.linear() = rotation;
  bone.rest_T.translation() = tail;
  bone.length = length;
  bone.xzx_min = Vec3::Constant(-180);
  bone.xzx_max = Vec3::Constant(180);
  return bone;
}

Affine RigidTransform(const Vec3& axis, double degrees, const Vec3& translation) {
  Affine t = Affine::Identity();
  t.linear() =
      Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis.normalized()).toRotationMatrix();
  t.translation() = translation;
  return t;
}

Affine RotationAbout(const Vec3& axis, double degrees, const Vec3& pivot) {
  return Eigen::Translation3d(pivot) * RigidTransform(axis, degrees, Vec3::Zero()) *
         Eigen::Translation3d(-pivot);
}

rig::Skeleton MakeChain(int count, double length, double limit_degrees) {
  std::vector<rig::Bone> bones;
  for (int i = 0; i < count; ++i) {
    bones.push_back(MakeBone(i - 1, Vec3(i * length, 0, 0), length));
    bones.back().xzx_min = Vec3::Constant(-limit_degrees);
    bones.back().xzx_max = Vec3::Constant(limit_degrees);
  }
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(bones), "chain");
  assert(skeleton.ok());
  return std::move(skeleton).value();
}

rig::Rig MakeChainRig(int count, double length) {
  rig::Rig rig;
  rig.name = "chain";
  rig.skeleton = MakeChain(count, length);
  return rig;
}

}  // namespace marionette::testing
