#include "core/kinematics/world_rotation_to_angles.h"

#include <gtest/gtest.h>

#include <numbers>

namespace marionette::kinematics {
namespace {

Mat3 About(const Vec3& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * std::numbers::pi / 180, axis).toRotationMatrix();
}

TEST(WorldRotationToAngles, AWorldTurnBecomesTheLocalOneInTheParentFrame) {
  // Frame at rest: a world turn about z is the bend θ2.
  EXPECT_LE((AnglesAfterWorldRotation(Mat3::Identity(), Vec3::Zero(), About(Vec3::UnitZ(), 90),
                                      Vec3::Zero()) -
             Vec3(0, 90, 0))
                .norm(),
            1e-12);
  // Parent frame Rx(90°): world y is the frame's −z, so 90° about world y bends by −90°.
  EXPECT_LE((AnglesAfterWorldRotation(About(Vec3::UnitX(), 90), Vec3::Zero(),
                                      About(Vec3::UnitY(), 90), Vec3::Zero()) -
             Vec3(0, -90, 0))
                .norm(),
            1e-12);
  // A turn about the bone's own axis adds to its twist, nearest the reference (no wrap).
  const Vec3 turned = AnglesAfterWorldRotation(Mat3::Identity(), Vec3(170, 0, 0),
                                               About(Vec3::UnitX(), 30), Vec3(170, 0, 0));
  EXPECT_NEAR(turned.x() + turned.z(), 200, 1e-9);
  EXPECT_NEAR(turned.y(), 0, 1e-9);
}

}  // namespace
}  // namespace marionette::kinematics
