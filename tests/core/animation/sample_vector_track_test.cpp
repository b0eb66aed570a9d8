#include "core/animation/sample_vector_track.h"

#include <gtest/gtest.h>

namespace marionette::animation {
namespace {

std::vector<VectorKey> Keys(Interpolation interpolation) {
  return {{0.0, Vec3(0, 0, 0), interpolation, Vec3::Zero(), Vec3(2, 0, 0)},
          {2.0, Vec3(4, -2, 1), interpolation, Vec3(0, 6, 0), Vec3::Zero()},
          {3.0, Vec3(4, 0, 1), interpolation}};
}

TEST(SampleVectorKeys, StepHoldsAndLinearInterpolates) {
  EXPECT_EQ(SampleVectorKeys(Keys(Interpolation::kStep), 1.9), Vec3(0, 0, 0));
  EXPECT_EQ(SampleVectorKeys(Keys(Interpolation::kStep), 2.0), Vec3(4, -2, 1));
  EXPECT_EQ(SampleVectorKeys(Keys(Interpolation::kLinear), 0.5), Vec3(1, -0.5, 0.25));
  EXPECT_EQ(SampleVectorKeys(Keys(Interpolation::kLinear), 2.5), Vec3(4, -1, 1));
}

TEST(SampleVectorKeys, OutsideTheKeysTheEndKeysHold) {
  EXPECT_EQ(SampleVectorKeys(Keys(Interpolation::kLinear), -1.0), Vec3(0, 0, 0));
  EXPECT_EQ(SampleVectorKeys(Keys(Interpolation::kLinear), 7.0), Vec3(4, 0, 1));
  const std::vector<VectorKey> one = {{1.0, Vec3(1, 2, 3)}};
  EXPECT_EQ(SampleVectorKeys(one, 0.0), Vec3(1, 2, 3));
  EXPECT_EQ(SampleVectorKeys(one, 5.0), Vec3(1, 2, 3));
}

// glTF's cubic spline at s = 1/2 of the first segment (Δ = 2): h00 = h01 = 1/2, h10 = 1/8,
// h11 = −1/8, so v = ½·0 + (⅛·2)·(2, 0, 0) + ½·(4, −2, 1) − (⅛·2)·(0, 6, 0) = (2.5, −2.5, 0.5).
TEST(SampleVectorKeys, CubicSplineUsesTheKeysTangentsScaledByTheInterval) {
  const Vec3 v = SampleVectorKeys(Keys(Interpolation::kCubicSpline), 1.0);
  EXPECT_NEAR((v - Vec3(2.5, -2.5, 0.5)).norm(), 0, 1e-15);
}

// Catmull-Rom at t = 1: tangents m0 = (4, −2, 1) / 2 (one-sided), m1 = ((4, 0, 1) − 0) / 3;
// v = ½·0 + (⅛·2)·m0 + ½·(4, −2, 1) − (⅛·2)·m1.
TEST(SampleVectorKeys, CatmullRomUsesTheLecturesTangents) {
  const Vec3 m0 = Vec3(4, -2, 1) / 2, m1 = Vec3(4, 0, 1) / 3;
  const Vec3 expected = 0.25 * m0 + 0.5 * Vec3(4, -2, 1) - 0.25 * m1;
  const Vec3 v = SampleVectorKeys(Keys(Interpolation::kCatmullRom), 1.0);
  EXPECT_NEAR((v - expected).norm(), 0, 1e-15);
}

// Catmull-Rom, linear and cubic segments in one track, at uneven times, become glTF cubic-spline
// keys that sample the same curve everywhere, before, between and after the keys; a step cannot.
TEST(AsCubicSplineKeys, MixedSegmentsGiveTheSameCurve) {
  const std::vector<VectorKey> keys = {
      {0.0, Vec3(0, 1, 2), Interpolation::kCatmullRom},
      {0.3, Vec3(1, -1, 0.5), Interpolation::kCatmullRom},
      {1.0, Vec3(2, 0, 0), Interpolation::kLinear},
      {1.25, Vec3(-1, 3, 1), Interpolation::kCubicSpline, Vec3(5, 5, 5), Vec3(1, -2, 0.5)},
      {2.0, Vec3(0, 0, 0), Interpolation::kBezier, Vec3(3, 0, -1), Vec3::Zero()},
      {2.1, Vec3(1, 1, 1), Interpolation::kStep}};
  const std::optional<std::vector<VectorKey>> cubic = AsCubicSplineKeys(keys);
  ASSERT_TRUE(cubic.has_value());
  ASSERT_EQ(cubic->size(), keys.size());
  double worst = 0;
  for (double t = -0.5; t <= 2.6; t += 0.001) {
    for (const VectorKey& key : *cubic) EXPECT_EQ(key.interpolation, Interpolation::kCubicSpline);
    worst = std::max(worst, (SampleVectorKeys(*cubic, t) - SampleVectorKeys(keys, t)).norm());
  }
  EXPECT_LE(worst, 1e-12);
  std::vector<VectorKey> stepped = keys;
  stepped[1].interpolation = Interpolation::kStep;
  EXPECT_FALSE(AsCubicSplineKeys(stepped).has_value());
}

TEST(SampleClipTranslations, BonesWithoutATrackStayAtRestAndNoTrackGivesNone) {
  Clip clip;
  std::vector<Vec3> values;
  SampleClipTranslations(clip, 0.0, 3, &values);
  EXPECT_TRUE(values.empty());
  SampleClipScales(clip, 0.0, 3, &values);
  EXPECT_TRUE(values.empty());
  clip.translations.push_back({1, Keys(Interpolation::kLinear)});
  clip.scales.push_back({2, {{0.0, Vec3(2, 2, 2)}}});
  SampleClipTranslations(clip, 0.5, 3, &values);
  EXPECT_EQ(values, (std::vector<Vec3>{Vec3::Zero(), Vec3(1, -0.5, 0.25), Vec3::Zero()}));
  SampleClipScales(clip, 0.5, 3, &values);
  EXPECT_EQ(values, (std::vector<Vec3>{Vec3::Ones(), Vec3::Ones(), Vec3(2, 2, 2)}));
}

}  // namespace
}  // namespace marionette::animation
