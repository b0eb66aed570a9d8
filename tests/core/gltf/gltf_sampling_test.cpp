#include "core/gltf/gltf_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace marionette::gltf {
namespace {

using io::GltfChannel;
using io::GltfInterpolation;

GltfChannel Channel(GltfInterpolation interpolation, std::vector<double> times,
                    std::vector<std::vector<double>> rows) {
  GltfChannel c;
  c.interpolation = interpolation;
  c.times = std::move(times);
  c.values.resize(static_cast<Eigen::Index>(rows.size()),
                  static_cast<Eigen::Index>(rows[0].size()));
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t k = 0; k < rows[r].size(); ++k) {
      c.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = rows[r][k];
    }
  }
  return c;
}

TEST(GltfSampling, LinearInterpolatesAndClampsOutsideTheKeys) {
  const GltfChannel c = Channel(GltfInterpolation::kLinear, {1, 3}, {{0, 0, 0}, {2, 4, 6}});
  EXPECT_TRUE(SampleVec3(c, 1.5).isApprox(Vec3(0.5, 1, 1.5)));
  EXPECT_EQ(SampleVec3(c, 0), Vec3(0, 0, 0));  // before the first key
  EXPECT_EQ(SampleVec3(c, 9), Vec3(2, 4, 6));  // after the last
}

TEST(GltfSampling, StepHoldsThePreviousKey) {
  const GltfChannel c = Channel(GltfInterpolation::kStep, {0, 2}, {{1, 1, 1}, {5, 5, 5}});
  EXPECT_EQ(SampleVec3(c, 1.999), Vec3(1, 1, 1));
  EXPECT_EQ(SampleVec3(c, 2), Vec3(5, 5, 5));
}

TEST(GltfSampling, CubicSplineScalesTangentsByTheInterval) {
  // Keys at 0 and 2 s: (in, value, out) = (0, 0, 3) and (0, 2, 0) in x. At s = 1/2 the Hermite
  // basis is h00 = h01 = 1/2, h10 = 1/8, h11 = −1/8, Δ = 2: 0 + 2·(1/8)·3 + 1/2·2 − 0 = 1.75.
  const GltfChannel c = Channel(GltfInterpolation::kCubicSpline, {0, 2},
                                {{0, 0, 0}, {0, 0, 0}, {3, 0, 0}, {0, 0, 0}, {2, 0, 0}, {0, 0, 0}});
  EXPECT_NEAR(SampleVec3(c, 1).x(), 1.75, 1e-15);
  EXPECT_EQ(SampleVec3(c, 2), Vec3(2, 0, 0));
  EXPECT_EQ(SampleVec3(c, -1), Vec3(0, 0, 0));  // clamps to the value, not a tangent
}

double AngleAboutZ(const Quat& q) {
  const Vec3 x = q * Vec3::UnitX();
  return std::atan2(x.y(), x.x()) * 180 / std::numbers::pi;
}

TEST(GltfSampling, RotationsSlerpTheShortWay) {
  const double h = std::sqrt(0.5);
  // Identity to 90° about z, the second key stored negated (the same rotation).
  const GltfChannel c = Channel(GltfInterpolation::kLinear, {0, 1}, {{0, 0, 0, 1}, {0, 0, -h, -h}});
  EXPECT_NEAR(AngleAboutZ(SampleRotation(c, 0.5)), 45, 1e-12);
  EXPECT_NEAR(AngleAboutZ(SampleRotation(c, 0.25)), 22.5, 1e-12);  // slerp: constant speed
  // Keys that are not unit length (rounded in files) are normalised.
  const GltfChannel rounded = Channel(GltfInterpolation::kStep, {0}, {{0, 0, 0, 2}});
  EXPECT_TRUE(SampleRotation(rounded, 0).isApprox(Quat::Identity()));
}

}  // namespace
}  // namespace marionette::gltf
