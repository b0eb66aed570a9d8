// GltfFrameSource on tests/support TwoJointScene: root joint at (1, 0, 0), joint 1 two above it,
// the skinned mesh on node 2 (moved to x = 100, which skinning ignores); animation 0 turns the
// root 90° about +z by t = 1.
#include "core/gltf/gltf_frame_source.h"

#include <gtest/gtest.h>

#include "tests/support/gltf_scenes.h"
#include "tests/support/matchers.h"

namespace marionette::gltf {
namespace {

using testing::IsNearPoint;
using testing::IsNearTransform;

TEST(GltfFrameSource, JointsAreBonesAndTheMeshNodeIsAMesh) {
  const io::GltfScene scene = testing::TwoJointScene();
  const GltfFrameSource source(scene, 0);
  const std::vector<io::EvalBone> bones = source.Bones();
  ASSERT_EQ(bones.size(), 2u);
  EXPECT_EQ(bones[0].parent, -1);
  EXPECT_EQ(bones[1].parent, 0);
  const std::vector<io::EvalMesh> meshes = source.Meshes();
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].node, 2);
  EXPECT_EQ(meshes[0].primitive, 0);
  EXPECT_EQ(meshes[0].vertex_count, 2);
}

// At rest the joint matrices are the identity (bind pose) and the vertices are as stored.
TEST(GltfFrameSource, TheRestFrameIsTheBindPose) {
  const io::GltfScene scene = testing::TwoJointScene();
  const frame::Frame rest = GltfFrameSource(scene, 0).Rest({.skin = true});
  ASSERT_EQ(rest.transforms.size(), 2u);
  EXPECT_THAT(rest.transforms[1], IsNearTransform(Affine::Identity(), 1e-12));
  EXPECT_THAT(rest.tips[1], IsNearPoint(Vec3(1, 2, 0), 1e-12));
  ASSERT_EQ(rest.positions.size(), 1u);
  EXPECT_THAT(Vec3(rest.positions[0].row(0)), IsNearPoint(Vec3(1, 3, 0), 1e-12));
  EXPECT_TRUE(rest.xzx.empty());
}

// At t = 1 the root has turned 90° about +z about (1, 0, 0): joint 1 (0, 2, 0) above it goes to
// (−2, 0, 0) from it, so to (−1, 0, 0); the vertex (1, 3, 0) on joint 1 to (−2, 0, 0).
TEST(GltfFrameSource, TheAnimationTurnsTheChain) {
  const io::GltfScene scene = testing::TwoJointScene();
  const frame::Frame turned = GltfFrameSource(scene, 0).At(1.0, {.skin = true});
  EXPECT_THAT(turned.tips[0], IsNearPoint(Vec3(1, 0, 0), 1e-12));
  EXPECT_THAT(turned.tips[1], IsNearPoint(Vec3(-1, 0, 0), 1e-12));
  EXPECT_THAT(Vec3(turned.positions[0].row(0)), IsNearPoint(Vec3(-2, 0, 0), 1e-12));
  EXPECT_TRUE(GltfFrameSource(scene, 0).At(1.0, {}).positions.empty());
  // No animation (−1): every time is the rest frame.
  EXPECT_THAT(GltfFrameSource(scene, -1).At(1.0, {}).tips[1], IsNearPoint(Vec3(1, 2, 0), 1e-12));
}

}  // namespace
}  // namespace marionette::gltf
