// RigFrameSource: a rig with its clip behind the FrameSource interface.
#include "core/frame/rig_frame_source.h"

#include <gtest/gtest.h>

#include "tests/support/matchers.h"
#include "tests/support/rig_builders.h"

namespace marionette::frame {
namespace {

using testing::IsNearPoint;

TEST(RigFrameSource, ListsTheBonesAndTheMeshNamedAfterTheRig) {
  rig::Rig rig = testing::MakeChainRig(3, 1.0);
  const animation::Clip clip;
  EXPECT_TRUE(RigFrameSource(rig, clip).Meshes().empty());
  rig.mesh.vertices = MatX3d::Zero(4, 3);
  const RigFrameSource source(rig, clip);
  const std::vector<io::EvalBone> bones = source.Bones();
  ASSERT_EQ(bones.size(), 3u);
  EXPECT_EQ(bones[2].parent, 1);
  EXPECT_EQ(bones[2].name, rig.skeleton.bone(2).name);
  ASSERT_EQ(source.Meshes().size(), 1u);
  EXPECT_EQ(source.Meshes()[0].name, "chain");
  EXPECT_EQ(source.Meshes()[0].vertex_count, 4);
}

// Rest is all zeros, or the pose given (eval --pose); At samples the clip.
TEST(RigFrameSource, RestIsTheGivenPoseAndAtSamplesTheClip) {
  const rig::Rig rig = testing::MakeChainRig(2, 1.0);
  animation::Clip clip;
  clip.tracks.push_back({.bone = 0, .keys = {{.time = 0, .xzx = Vec3(0, 90, 0)}}});
  EXPECT_THAT(RigFrameSource(rig, clip).Rest({}).tips[1], IsNearPoint(Vec3(2, 0, 0), 1e-12));
  EXPECT_THAT(RigFrameSource(rig, clip).At(3.0, {}).tips[1], IsNearPoint(Vec3(0, 2, 0), 1e-12));
  const RigFrameSource posed(rig, clip, {Vec3::Zero(), Vec3(0, -90, 0)});
  EXPECT_THAT(posed.Rest({}).tips[1], IsNearPoint(Vec3(1, -1, 0), 1e-12));
}

}  // namespace
}  // namespace marionette::frame
