#include "core/kinematics/world_rotation_to_angles.h"

#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::kinematics {

Vec3 AnglesAfterWorldRotation(const Mat3& parent_frame, const Vec3& angles, const Mat3& world,
                              const Vec3& reference) {
  const Mat3 local =
      parent_frame.transpose() * world * parent_frame * EulerAnglesToRotation(angles);
  return RotationToEulerAngles(local, reference);
}

}  // namespace marionette::kinematics
