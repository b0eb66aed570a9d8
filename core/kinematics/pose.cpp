#include "core/kinematics/pose.h"

#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::kinematics {

Pose RestPose(int bone_count) {
  Pose pose;
  pose.rotations.assign(static_cast<size_t>(bone_count), Mat3::Identity());
  return pose;
}

Pose PoseFromEulerAngles(std::span<const Vec3> xzx_degrees) {
  Pose pose;
  pose.rotations.reserve(xzx_degrees.size());
  for (const Vec3& xzx : xzx_degrees) pose.rotations.push_back(EulerAnglesToRotation(xzx));
  return pose;
}

}  // namespace marionette::kinematics
