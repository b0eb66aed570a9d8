// Quaternion tracks as angle tracks only where nothing is lost.
#include "core/animation/lossless_angle_track.h"

#include <gtest/gtest.h>

#include "core/animation/sample_track.h"
#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::animation {
namespace {

Key RotationKey(double time, const Vec3& xzx, Interpolation interpolation) {
  Key key{time, Vec3::Zero(), interpolation};
  key.rotation = Quat(kinematics::EulerAnglesToRotation(xzx)).coeffs();
  return key;
}

// Only the bend changes: slerp turns about one fixed axis, exactly as the bend angle's lerp.
TEST(LosslessAngleTrack, ASlerpAboutOneAngleBecomesLinearAngleKeys) {
  const Track track{3,
                    {RotationKey(0, {30, 10, -20}, Interpolation::kLinear),
                     RotationKey(1, {30, 70, -20}, Interpolation::kLinear),
                     RotationKey(2, {30, 70, 40}, Interpolation::kStep)},
                    true};
  const std::optional<Track> angles = LosslessAngleTrack(track);
  ASSERT_TRUE(angles);
  EXPECT_FALSE(angles->quaternion);
  EXPECT_EQ(angles->bone, 3);
  ASSERT_EQ(angles->keys.size(), 3u);
  EXPECT_TRUE(angles->keys[1].xzx.isApprox(Vec3(30, 70, -20), 1e-9));
  EXPECT_EQ(angles->keys[1].interpolation, Interpolation::kLinear);
  EXPECT_EQ(angles->keys[2].interpolation, Interpolation::kStep);
  EXPECT_NEAR(SampleTrack(*angles, 0.5)[1], 40, 1e-9);
}

// Two angles changing at once: slerp's great arc is no angle lerp.
TEST(LosslessAngleTrack, ASlerpThatTurnsTwoAnglesIsNotLossless) {
  const Track track{0,
                    {RotationKey(0, {0, 0, 0}, Interpolation::kLinear),
                     RotationKey(1, {60, 45, 0}, Interpolation::kLinear)},
                    true};
  EXPECT_FALSE(LosslessAngleTrack(track));
}

TEST(LosslessAngleTrack, CubicSplineKeysAreNeverLosslessAndStepKeysAlways) {
  Track cubic{0, {RotationKey(0, {0, 10, 0}, Interpolation::kCubicSpline)}, true};
  EXPECT_FALSE(LosslessAngleTrack(cubic));
  const Track steps{0,
                    {RotationKey(0, {10, 20, 30}, Interpolation::kStep),
                     RotationKey(1, {-100, 45, 170}, Interpolation::kStep)},
                    true};
  EXPECT_TRUE(LosslessAngleTrack(steps));
}

TEST(LosslessAngleTrack, AnAngleTrackIsItself) {
  const Track track{1, {Key{0, Vec3(1, 2, 3), Interpolation::kBezier}}};
  EXPECT_EQ(LosslessAngleTrack(track), track);
}

}  // namespace
}  // namespace marionette::animation
