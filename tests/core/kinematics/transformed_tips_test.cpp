// Bone tips and tails in posed space, on a two-bone chain along +x (bones of length 1).
#include "core/kinematics/transformed_tips.h"

#include <gtest/gtest.h>

#include "core/kinematics/forward_kinematics.h"
#include "tests/support/matchers.h"
#include "tests/support/rig_builders.h"

namespace marionette::kinematics {
namespace {

using testing::IsNearPoint;

TEST(TransformedTips, AtRestTheTipsAndTailsLieAlongTheChain) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const AffineList rest(2, Affine::Identity());
  const std::vector<Vec3> tips = TransformedTips(chain, rest);
  const std::vector<Vec3> tails = TransformedTails(chain, rest);
  EXPECT_THAT(tails[0], IsNearPoint(Vec3(0, 0, 0), 1e-15));
  EXPECT_THAT(tips[0], IsNearPoint(Vec3(1, 0, 0), 1e-15));
  EXPECT_THAT(tails[1], IsNearPoint(Vec3(1, 0, 0), 1e-15));
  EXPECT_THAT(tips[1], IsNearPoint(Vec3(2, 0, 0), 1e-15));
}

// Bone 1 bends 90° about z at its tail (1, 0, 0): its tip goes to (1, 1, 0), its tail stays.
TEST(TransformedTips, ABendMovesTheTipAboutTheTail) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const std::vector<Vec3> pose = {Vec3::Zero(), Vec3(0, 90, 0)};
  const AffineList posed = PosedTransforms(chain, pose);
  EXPECT_THAT(TransformedTips(chain, posed)[1], IsNearPoint(Vec3(1, 1, 0), 1e-12));
  EXPECT_THAT(TransformedTails(chain, posed)[1], IsNearPoint(Vec3(1, 0, 0), 1e-12));
}

}  // namespace
}  // namespace marionette::kinematics
