#include "core/kinematics/euler_angles_to_rotations_f.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/base/angles.h"
#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::kinematics {
namespace {

// Multiples of 90° land on the quadrant exactly: sin 90° = 1, cos 180° = −1, and so on, and 30°
// gives a half within rounding.
TEST(SinCosDegrees, QuadrantsAreExactAndThirtyDegreesIsAHalf) {
  const Float8 degrees = {0, 90, 180, 270, -90, 450, -360, 30};
  Float8 s, c;
  SinCosDegrees(degrees, &s, &c);
  const float sine[7] = {0, 1, 0, -1, -1, 1, 0}, cosine[7] = {1, 0, -1, 0, 0, 0, 1};
  for (int l = 0; l < 7; ++l) {
    EXPECT_EQ(s[l], sine[l]) << degrees[l];
    EXPECT_EQ(c[l], cosine[l]) << degrees[l];
  }
  EXPECT_NEAR(s[7], 0.5, 6e-8);
  EXPECT_NEAR(c[7], std::sqrt(3.0) / 2, 6e-8);
}

// 80,000 random angles over ±720°, and 8,000 each over ±1e5° and ±5e7° (where 90 q needs two
// exact products): within 1e-6 of the double sine and cosine of the same float angle (quadrant
// boundaries included, where r is ±45°).
TEST(SinCosDegrees, IsWithinTheContractOfTheDoubleFunctions) {
  std::mt19937 rng(3);
  double worst = 0;
  for (const double range : {720.0, 1e5, 5e7}) {
    std::uniform_real_distribution<float> u(static_cast<float>(-range), static_cast<float>(range));
    for (int i = 0; i < (range < 1000 ? 10000 : 1000); ++i) {
      Float8 d;
      for (int l = 0; l < 8; ++l)
        d[l] = l == 0 ? 45.0f + 90.0f * static_cast<float>(i % 9) : u(rng);
      Float8 s, c;
      SinCosDegrees(d, &s, &c);
      for (int l = 0; l < 8; ++l) {
        worst = std::max({worst, std::abs(s[l] - std::sin(Radians(d[l]))),
                          std::abs(c[l] - std::cos(Radians(d[l])))});
      }
    }
  }
  std::printf("SinCosDegrees: largest error %.3g\n", worst);
  EXPECT_LE(worst, 1e-6);
}

// 21 bones (two full blocks and part of a third) of random angles over ±720°: every entry within
// 1e-6 of EulerAnglesToRotation of the same float angles; the padding lanes are the identity.
TEST(EulerAnglesToRotationsF, IsWithinTheContractOfTheDoubleRotation) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-720, 720);
  std::vector<Float4> angles(21);
  for (Float4& a : angles) a = Float4{u(rng), u(rng), u(rng), 123};
  RotationBlocksF blocks;
  EulerAnglesToRotationsF(angles, &blocks);
  ASSERT_EQ(blocks.size(), 3u);
  double worst = 0;
  for (size_t b = 0; b < angles.size(); ++b) {
    const Mat3 r = EulerAnglesToRotation(Vec3(angles[b][0], angles[b][1], angles[b][2]));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        worst = std::max(worst, std::abs(blocks[b / 8].m[i][j][b % 8] - r(i, j)));
      }
    }
  }
  for (int l = 21 % 8; l < 8; ++l) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_EQ(blocks[2].m[i][j][l], i == j ? 1.0f : 0.0f);
    }
  }
  std::printf("EulerAnglesToRotationsF: largest entry error %.3g\n", worst);
  EXPECT_LE(worst, 1e-6);
}

}  // namespace
}  // namespace marionette::kinematics
