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

Mat3 ScaleMatrix(const Quat& axes, const Vec3& scale) {
  const Mat3 q = axes.toRotationMatrix();
  return q * scale.asDiagonal() * q.transpose();
}

Mat3 LocalLinear(const Pose& pose, const Quat& scale_axes, int i) {
  const Mat3& r = pose.rotations[static_cast<size_t>(i)];
  if (pose.scales.empty()) return r;
  return r * ScaleMatrix(scale_axes, pose.scales[static_cast<size_t>(i)]);
}

}  // namespace marionette::kinematics
