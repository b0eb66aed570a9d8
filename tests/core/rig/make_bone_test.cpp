#include "core/rig/make_bone.h"

#include <gtest/gtest.h>

namespace marionette::rig {
namespace {

TEST(MakeBone, FrameRunsAlongTheBoneAndBendsTowardTheGivenSide) {
  // From (1,2,3) to (1,2,5): x = +z, length 2; bend toward (1,1,0) keeps only its part
  // perpendicular to x, so y = (1,1,0)/√2 and z = x × y = (−1,1,0)/√2.
  const Bone bone = MakeBone("shin", 4, Vec3(1, 2, 3), Vec3(1, 2, 5), Vec3(1, 1, 7));
  const double h = std::sqrt(0.5);
  EXPECT_EQ(bone.name, "shin");
  EXPECT_EQ(bone.parent, 4);
  EXPECT_DOUBLE_EQ(bone.length, 2);
  EXPECT_EQ(bone.rest_T.translation(), Vec3(1, 2, 3));
  EXPECT_NEAR((bone.rest_T.linear().col(0) - Vec3(0, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((bone.rest_T.linear().col(1) - Vec3(h, h, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((bone.rest_T.linear().col(2) - Vec3(-h, h, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((bone.rest_T * Vec3(bone.length, 0, 0) - Vec3(1, 2, 5)).norm(), 0, 1e-15);
  EXPECT_EQ(bone.xzx_min, Vec3::Zero());
  EXPECT_EQ(bone.weight_column, -1);
}

}  // namespace
}  // namespace marionette::rig
