#include "core/kinematics/offset_rest_skeleton.h"

#include <gtest/gtest.h>

#include <random>

#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"
#include "tests/support/rig_builders.h"

namespace marionette::kinematics {
namespace {

// Random rotations with random bone translations and a root translation on the humanoid: the
// moved skeleton's forward kinematics of the rotations alone gives the same heads and tips as
// the original's with the translations (T'_i · P_i = T_i), and the same bone lengths.
TEST(OffsetRestSkeleton, RotationsAloneGiveTheTranslatedPose) {
  const rig::Skeleton s = testing::MakeTPoseHumanoid();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-60, 60), shift(-0.2, 0.2);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Vec3> xzx, translations;
    for (int i = 0; i < s.size(); ++i) {
      xzx.emplace_back(angle(rng), angle(rng), angle(rng));
      translations.emplace_back(shift(rng), shift(rng), shift(rng));
    }
    const Vec3 root(shift(rng), shift(rng), shift(rng));
    Pose pose = PoseFromEulerAngles(xzx);
    pose.root_translation = root;
    pose.translations = translations;
    AffineList expected;
    ForwardKinematics(s, pose, &expected);
    const rig::Skeleton moved = OffsetRestSkeleton(s, root, translations);
    ASSERT_EQ(moved.size(), s.size());
    const AffineList got = PosedTransforms(moved, xzx);
    const std::vector<Vec3> want_tips = TransformedTips(s, expected);
    const std::vector<Vec3> got_tips = TransformedTips(moved, got);
    for (int i = 0; i < s.size(); ++i) {
      const size_t b = static_cast<size_t>(i);
      EXPECT_EQ(moved.bone(i).name, s.bone(i).name);
      EXPECT_EQ(moved.bone(i).length, s.bone(i).length);
      EXPECT_NEAR((got_tips[b] - want_tips[b]).norm(), 0, 1e-12) << s.bone(i).name;
      const Vec3 head = expected[b] * s.bone(i).rest_T.translation();
      EXPECT_NEAR((got[b] * moved.bone(i).rest_T.translation() - head).norm(), 0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace marionette::kinematics
