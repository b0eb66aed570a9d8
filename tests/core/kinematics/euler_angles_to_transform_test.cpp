#include "core/kinematics/euler_angles_to_transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace marionette::kinematics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(EulerAngles, SingleAxisMatricesByHand) {
  Mat3 rx90;
  rx90 << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // y -> z, z -> -y
  EXPECT_TRUE(RotationX(90).isApprox(rx90, 1e-15));
  Mat3 rz90;
  rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // x -> y, y -> -x
  EXPECT_TRUE(RotationZ(90).isApprox(rz90, 1e-15));
  const double c = std::cos(30 * kDeg), s = std::sin(30 * kDeg);
  Mat3 rz30;
  rz30 << c, -s, 0, s, c, 0, 0, 0, 1;
  EXPECT_TRUE(RotationZ(30).isApprox(rz30, 1e-15));
}

TEST(EulerAngles, OnlyTheBendMovesTheBoneAxisAndTheSecondTwistTurnsIt) {
  // R (1,0,0) = (cos θ2, sin θ2 cos θ3, sin θ2 sin θ3): θ1 twists about the bone itself.
  const Vec3 x = EulerAnglesToRotation(Vec3(30, 45, 60)) * Vec3::UnitX();
  const double c2 = std::cos(45 * kDeg), s2 = std::sin(45 * kDeg);
  const double c3 = std::cos(60 * kDeg), s3 = std::sin(60 * kDeg);
  EXPECT_NEAR(x.x(), c2, 1e-15);
  EXPECT_NEAR(x.y(), s2 * c3, 1e-15);
  EXPECT_NEAR(x.z(), s2 * s3, 1e-15);
  // R (0,1,0) = (−s2 c1, c3 c2 c1 − s3 s1, s3 c2 c1 + c3 s1), worked out factor by factor.
  const double c1 = std::cos(30 * kDeg), s1 = std::sin(30 * kDeg);
  const Vec3 y = EulerAnglesToRotation(Vec3(30, 45, 60)) * Vec3::UnitY();
  EXPECT_NEAR(y.x(), -s2 * c1, 1e-15);
  EXPECT_NEAR(y.y(), c3 * c2 * c1 - s3 * s1, 1e-15);
  EXPECT_NEAR(y.z(), s3 * c2 * c1 + c3 * s1, 1e-15);
}

TEST(EulerAngles, ProductOrderIsRx3Rz2Rx1) {
  const Mat3 expected = RotationX(-70) * RotationZ(25) * RotationX(110);
  EXPECT_TRUE(EulerAnglesToRotation(Vec3(110, 25, -70)).isApprox(expected, 1e-15));
  EXPECT_FALSE(EulerAnglesToRotation(Vec3(110, 25, -70))
                   .isApprox(RotationX(110) * RotationZ(25) * RotationX(-70), 1e-6));
}

TEST(EulerAngles, RandomRotationsAreOrthonormal) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-720, 720);
  for (int i = 0; i < 1000; ++i) {
    const Mat3 r = EulerAnglesToRotation(Vec3(angle(rng), angle(rng), angle(rng)));
    EXPECT_TRUE((r.transpose() * r).isIdentity(1e-13));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-13);
  }
}

TEST(EulerAngles, TransformHasNoTranslation) {
  const Affine t = EulerAnglesToTransform(Vec3(10, 20, 30));
  EXPECT_TRUE(t.translation().isZero());
  EXPECT_TRUE(t.linear().isApprox(EulerAnglesToRotation(Vec3(10, 20, 30))));
}

}  // namespace
}  // namespace marionette::kinematics
