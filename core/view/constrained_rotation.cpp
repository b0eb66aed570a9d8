#include "core/view/constrained_rotation.h"

#include <cassert>
#include <numbers>

#include "core/base/angles.h"
#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/world_rotation_to_angles.h"

namespace marionette::view {

RotateConstraint AfterAxisKey(const RotateConstraint& current, int axis) {
  assert(axis >= 0 && axis < 3 && "axis is 0, 1 or 2");
  if (current.axis == axis && current.kind == RotateAxisKind::kWorld) {
    return {RotateAxisKind::kLocal, axis};
  }
  if (current.axis == axis && current.kind == RotateAxisKind::kLocal) return {};
  return {RotateAxisKind::kWorld, axis};
}

RotateConstraint AfterRotateKey(const RotateConstraint& current) {
  if (current.kind == RotateAxisKind::kTrackball) return {};
  return {RotateAxisKind::kTrackball, 0};
}

std::string ConstraintName(const RotateConstraint& constraint) {
  const std::string letter(1, static_cast<char>('X' + constraint.axis));
  switch (constraint.kind) {
    case RotateAxisKind::kView:
      return "view axis";
    case RotateAxisKind::kTrackball:
      return "trackball";
    case RotateAxisKind::kWorld:
      return "world " + letter;
    case RotateAxisKind::kLocal:
      return "local " + letter;
  }
  return "";
}

Mat3 BoneRotationStart::PosedFrame() const {
  return parent_frame * kinematics::EulerAnglesToRotation(angles);
}

Vec3 ConstraintAxis(const RotateConstraint& constraint, const BoneRotationStart& bone,
                    const Vec3& eye) {
  switch (constraint.kind) {
    case RotateAxisKind::kWorld:
      return Vec3::Unit(constraint.axis);
    case RotateAxisKind::kLocal:
      return bone.PosedFrame().col(constraint.axis).normalized();
    case RotateAxisKind::kView:
    case RotateAxisKind::kTrackball:
      break;
  }
  assert(constraint.kind == RotateAxisKind::kView && "the trackball has no axis");
  const Vec3 towards_eye = eye - bone.joint;
  return towards_eye.squaredNorm() > 0 ? Vec3(towards_eye.normalized()) : Vec3::UnitZ();
}

Vec3 AnglesAfterWorldRotation(const BoneRotationStart& bone, const Mat3& world,
                              const Vec3& reference) {
  return kinematics::AnglesAfterWorldRotation(bone.parent_frame, bone.angles, world, reference);
}

Vec3 AnglesAfterAxisRotation(const BoneRotationStart& bone, const RotateConstraint& constraint,
                             double degrees, const Vec3& eye, const Vec3& reference) {
  if (constraint == RotateConstraint{RotateAxisKind::kLocal, 0}) {
    return bone.angles + Vec3(degrees, 0, 0);
  }
  const Vec3 axis = ConstraintAxis(constraint, bone, eye);
  const Mat3 world = Eigen::AngleAxisd(Radians(degrees), axis).toRotationMatrix();
  return AnglesAfterWorldRotation(bone, world, reference);
}

}  // namespace marionette::view
