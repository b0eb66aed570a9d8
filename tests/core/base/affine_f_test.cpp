#include "core/base/affine_f.h"

#include <gtest/gtest.h>

namespace marionette {
namespace {

Affine RandomAffine(int seed) {
  std::srand(static_cast<unsigned>(seed));
  Affine t = Affine::Identity();
  t.linear() = Eigen::Matrix3d::Random();
  t.translation() = Vec3::Random();
  return t;
}

// The layout: columns padded to 4, the translation's pad 1; entries rounded to float.
TEST(AffineF, HoldsTheColumnsOfTheMatrixRoundedToFloat) {
  const Affine t = RandomAffine(3);
  const AffineF f = AffineF::FromAffine(t);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_EQ(f(i, j), static_cast<float>(t.matrix()(i, j)));
  }
  EXPECT_EQ(f.lo[3], 0.0f);
  EXPECT_EQ(f.lo[7], 0.0f);
  EXPECT_EQ(f.hi[3], 0.0f);
  EXPECT_EQ(f.hi[7], 1.0f);
  EXPECT_LE((f.ToAffine().matrix() - t.matrix()).cwiseAbs().maxCoeff(), 1e-7);
}

// Apply: a point gets the translation, a direction does not.
TEST(AffineF, ApplyMapsPointsAndDirections) {
  const Affine t = RandomAffine(4);
  const AffineF f = AffineF::FromAffine(t);
  const Vec3 p(0.5, -2, 1.25);
  const Float4 point = Apply(f.lo, f.hi, 0.5f, -2.0f, 1.25f, 1.0f);
  const Float4 direction = Apply(f.lo, f.hi, 0.5f, -2.0f, 1.25f, 0.0f);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(point[i], (t * p)[i], 1e-6);
    EXPECT_NEAR(direction[i], (t.linear() * p)[i], 1e-6);
  }
}

}  // namespace
}  // namespace marionette
