#include "core/kinematics/rotation_to_euler_angles.h"

#include <gtest/gtest.h>

#include <random>

#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::kinematics {
namespace {

TEST(RotationToEulerAngles, RoundTripsRandomAnglesExactlyNearTheReference) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-170, 170), bend(1, 179);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 xzx(angle(rng), bend(rng), angle(rng));
    const Vec3 back = RotationToEulerAngles(EulerAnglesToRotation(xzx), xzx);
    EXPECT_NEAR((back - xzx).norm(), 0, 1e-9) << xzx.transpose();
  }
}

TEST(RotationToEulerAngles, AnyAnswerReproducesTheRotation) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(-400, 400);
  for (int i = 0; i < 1000; ++i) {
    const Mat3 r = EulerAnglesToRotation(Vec3(angle(rng), angle(rng), angle(rng)));
    EXPECT_TRUE(EulerAnglesToRotation(RotationToEulerAngles(r)).isApprox(r, 1e-9));
  }
}

TEST(RotationToEulerAngles, StraightJointKeepsTheReferenceSplitAndShiftsBy360) {
  const Mat3 twist = RotationX(50);
  const Vec3 a = RotationToEulerAngles(twist, Vec3(20, 0, 30));  // θ1 + θ3 = 50
  EXPECT_NEAR(a.x() + a.z(), 50, 1e-9);
  EXPECT_NEAR(a.z(), 30, 1e-9);
  EXPECT_NEAR(a.y(), 0, 1e-9);
  const Vec3 spun =
      RotationToEulerAngles(EulerAnglesToRotation(Vec3(0, 30, -350)), Vec3(0, 30, -350));
  EXPECT_NEAR(spun.z(), -350, 1e-9);  // not wrapped to +10
}

}  // namespace
}  // namespace marionette::kinematics
