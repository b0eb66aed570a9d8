#include "core/skinning/dual_quaternion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "tests/support/rig_builders.h"

namespace marionette::skinning {
namespace {

double MaxDifference(const Affine& a, const Affine& b) {
  // The 3x4 part entry by entry (GCC 12's AVX-512 reduction of a 4x4 maxCoeff warns falsely).
  double worst = 0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c)
      worst = std::max(worst, std::abs(a.matrix()(r, c) - b.matrix()(r, c)));
  }
  return worst;
}

TEST(DualQuaternion, FromRigidByHand) {
  // Rz(90°) then translation t = (1, 2, 3): r = (cos 45°, 0, 0, sin 45°) = c (1, 0, 0, 1) in
  // (w, x, y, z), c = √½. d = ½ (0, t) r = ½ (−t·(0,0,c), c t + t × (0,0,c))
  //   = ½ (−3c, c (1,2,3) + c (2,−1,0)) = (−1.5c, 1.5c, 0.5c, 1.5c).
  const double c = std::sqrt(0.5);
  const DualQuaternion q =
      DualQuaternion::FromRigid(testing::RigidTransform(Vec3::UnitZ(), 90, Vec3(1, 2, 3)));
  EXPECT_NEAR((q.real.coeffs() - Eigen::Vector4d(0, 0, c, c)).norm(), 0, 1e-15);
  EXPECT_NEAR((q.dual.coeffs() - Eigen::Vector4d(1.5 * c, 0.5 * c, 1.5 * c, -1.5 * c)).norm(), 0,
              1e-15);
  // (1,0,0) -> Rz90 (1,0,0) + t = (0,1,0) + (1,2,3) = (1,3,3); directions ignore t.
  EXPECT_NEAR((q.TransformPoint(Vec3(1, 0, 0)) - Vec3(1, 3, 3)).norm(), 0, 1e-15);
  EXPECT_NEAR((q.RotateVector(Vec3(1, 0, 0)) - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((q.Translation() - Vec3(1, 2, 3)).norm(), 0, 1e-15);
}

TEST(DualQuaternion, IdentityIsExact) {
  const DualQuaternion q = DualQuaternion::FromRigid(Affine::Identity());
  EXPECT_EQ(q.real.coeffs(), DualQuaternion::Identity().real.coeffs());
  EXPECT_EQ(q.dual.coeffs().norm(), 0.0);
  EXPECT_EQ(q.TransformPoint(Vec3(0.3, -2.5, 7)), Vec3(0.3, -2.5, 7));
}

TEST(DualQuaternion, RandomRigidTransformsRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1), angle(-180, 180);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const Affine t = testing::RigidTransform(Vec3(unit(rng), unit(rng), unit(rng)), angle(rng),
                                             Vec3(unit(rng), unit(rng), unit(rng)) * 3);
    const DualQuaternion q = DualQuaternion::FromRigid(t);
    const Vec3 p(unit(rng), unit(rng), unit(rng));
    worst = std::max(worst, MaxDifference(q.ToAffine(), t));
    EXPECT_NEAR((q.TransformPoint(p) - t * p).norm(), 0, 1e-14);
    EXPECT_NEAR(q.RealNorm(), 1.0, 1e-15);
    EXPECT_NEAR(q.RealDot(DualQuaternion{q.dual, q.real}), 0.0, 1e-15);  // r · d = 0
  }
  std::printf("1000 random rigid transforms: worst |ToAffine(FromRigid(T)) - T| = %.2g\n", worst);
  EXPECT_LE(worst, 1e-14);
}

TEST(DualQuaternion, NegatedQuaternionIsTheSameTransform) {
  const Affine t = testing::RigidTransform(Vec3(1, -2, 0.5), 130, Vec3(0.2, 0.4, -1));
  DualQuaternion minus = DualQuaternion::Zero();
  minus.AddScaled(-1.0, DualQuaternion::FromRigid(t));
  EXPECT_LE(MaxDifference(minus.ToAffine(), t), 1e-15);
}

TEST(DualQuaternion, NormalizedDividesOutTheWeightScale) {
  // 3q and −2q are q (up to sign) after normalisation.
  const Affine t = testing::RigidTransform(Vec3(0.3, 1, -1), -75, Vec3(-1, 0.5, 2));
  const DualQuaternion q = DualQuaternion::FromRigid(t);
  for (double scale : {3.0, -2.0, 1e-3}) {
    DualQuaternion scaled = DualQuaternion::Zero();
    scaled.AddScaled(scale, q);
    EXPECT_LE(MaxDifference(scaled.Normalized().ToAffine(), t), 1e-14) << "scale " << scale;
  }
}

TEST(DualQuaternion, HalfwayBlendOfAScrewIsHalfTheScrew) {
  // ½ identity + ½ (Rz90, translation (0,0,2)). With c = √½: r = ((1+c)/2, 0, 0, c/2),
  // d = (−c/2, 0, 0, c/2) in (w, x, y, z); r · d = −c/4 ≠ 0, so d has a part along r.
  // |r|² = (1+c)/2, the angle is 2 atan(c/(1+c)) = 2 atan(tan 22.5°) = 45°, and the translation
  // vec(2 d r*)/|r|² = 2 (1+c)/4 / ((1+c)/2) = 1 along z: half the screw.
  DualQuaternion blend = DualQuaternion::Zero();
  blend.AddScaled(0.5, DualQuaternion::Identity());
  blend.AddScaled(
      0.5, DualQuaternion::FromRigid(testing::RigidTransform(Vec3::UnitZ(), 90, Vec3(0, 0, 2))));
  const double c = std::sqrt(0.5);
  EXPECT_NEAR(blend.RealDot(DualQuaternion{blend.dual, blend.real}), -c / 4, 1e-16);
  const DualQuaternion unit = blend.Normalized();
  std::printf("screw blend: r.d = %.6f before normalising, %.2g after\n", -c / 4,
              unit.RealDot(DualQuaternion{unit.dual, unit.real}));
  EXPECT_NEAR(unit.RealDot(DualQuaternion{unit.dual, unit.real}), 0.0, 1e-16);
  EXPECT_NEAR(unit.RealNorm(), 1.0, 1e-15);
  EXPECT_LE(
      MaxDifference(unit.ToAffine(), testing::RigidTransform(Vec3::UnitZ(), 45, Vec3(0, 0, 1))),
      1e-15);
  // The raw blend converts to the same transform: the 1/|r|² is folded into the conversion.
  EXPECT_LE(MaxDifference(blend.ToAffine(), unit.ToAffine()), 1e-15);
}

TEST(DualQuaternion, BlendOfRotationsAboutOnePivotRotatesAboutIt) {
  // ½ Rz(20°) + ½ Rz(100°), both about pivot (2, −1, 0.5): the real parts lie on one great
  // circle, so the blend is exactly Rz(60°) about the same pivot.
  const Vec3 pivot(2, -1, 0.5);
  DualQuaternion blend = DualQuaternion::Zero();
  blend.AddScaled(0.5, DualQuaternion::FromRigid(testing::RotationAbout(Vec3::UnitZ(), 20, pivot)));
  blend.AddScaled(0.5,
                  DualQuaternion::FromRigid(testing::RotationAbout(Vec3::UnitZ(), 100, pivot)));
  const Affine expected = testing::RotationAbout(Vec3::UnitZ(), 60, pivot);
  EXPECT_LE(MaxDifference(blend.Normalized().ToAffine(), expected), 1e-15);
}

TEST(DualQuaternion, NormalizedRemovesTheDualPartAlongTheRealPart) {
  // Adding k r to d changes only the scalar part of d r*, which Kavan's conversion ignores.
  const Affine t = testing::RigidTransform(Vec3(2, 1, 1), 40, Vec3(0.5, -0.5, 1.5));
  DualQuaternion q = DualQuaternion::FromRigid(t);
  q.dual.coeffs() += 0.3 * q.real.coeffs();
  const DualQuaternion unit = q.Normalized();
  EXPECT_NEAR(unit.RealDot(DualQuaternion{unit.dual, unit.real}), 0.0, 1e-16);
  EXPECT_LE(MaxDifference(unit.ToAffine(), t), 1e-15);
}

TEST(DualQuaternion, IsRigid) {
  const Affine rotation = testing::RigidTransform(Vec3(1, 2, 3), 77, Vec3(10, -20, 30));
  EXPECT_TRUE(IsRigid(rotation));
  EXPECT_TRUE(IsRigid(Affine::Identity()));
  Affine noisy = rotation;
  noisy.linear()(0, 1) += 1e-12;
  EXPECT_TRUE(IsRigid(noisy));
  // Uniform scale 1 + ε: LᵀL − I = (2ε + ε²) I and det − 1 ≈ 3ε.
  EXPECT_TRUE(IsRigid(rotation * Eigen::Scaling(1 + 1e-10)));
  EXPECT_FALSE(IsRigid(rotation * Eigen::Scaling(1 + 1e-8)));
  EXPECT_TRUE(IsRigid(rotation * Eigen::Scaling(1 + 1e-8), 1e-6));
  EXPECT_FALSE(IsRigid(rotation * Eigen::Scaling(2.0, 1.0, 1.0)));
  Affine shear = Affine::Identity();
  shear.linear()(0, 1) = 0.1;
  EXPECT_FALSE(IsRigid(shear));
  // A reflection is orthonormal but has det −1.
  Affine reflection = Affine::Identity();
  reflection.linear()(2, 2) = -1;
  EXPECT_FALSE(IsRigid(reflection));
  Affine not_a_number = rotation;
  not_a_number.linear()(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(IsRigid(not_a_number));
}

}  // namespace
}  // namespace marionette::skinning
