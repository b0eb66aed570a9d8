#include "core/gltf/gltf_eval_document.h"

#include <gtest/gtest.h>

#include "tests/support/gltf_scenes.h"

namespace marionette::gltf {
namespace {

TEST(GltfEvalDocument, JointsAreBonesAndMeshNodesAreMeshes) {
  io::GltfScene scene = testing::TwoJointScene();
  scene.nodes[0].name = "root";
  scene.nodes[1].name = "tip";
  const io::EvalDocument doc = GltfEvalDocument(scene, "two.gltf", 0, {}, 1, true);
  ASSERT_EQ(doc.bones.size(), 2u);
  EXPECT_EQ(doc.bones[0].name, "root");
  EXPECT_EQ(doc.bones[0].parent, -1);
  EXPECT_EQ(doc.bones[1].parent, 0);
  ASSERT_EQ(doc.meshes.size(), 1u);
  EXPECT_EQ(doc.meshes[0].node, 2);
  EXPECT_EQ(doc.meshes[0].primitive, 0);
  EXPECT_EQ(doc.meshes[0].vertex_count, 2);
  ASSERT_EQ(doc.samples.size(), 1u);
  EXPECT_TRUE(doc.samples[0].rest);
  // At bind, global · inverseBind is the identity and the tips are the joints' positions.
  EXPECT_TRUE(doc.samples[0].bone_transforms[1].matrix().isIdentity(1e-15));
  EXPECT_EQ(doc.samples[0].tips[1], Vec3(1, 2, 0));
}

TEST(GltfEvalDocument, SamplesTheAnimationAtEachTime) {
  const io::GltfScene scene = testing::TwoJointScene();
  const io::EvalDocument doc = GltfEvalDocument(scene, "two.gltf", 0, {0.0, 1.0, 5.0}, 2, true);
  ASSERT_EQ(doc.samples.size(), 3u);
  EXPECT_EQ(doc.samples[1].time, 1.0);
  EXPECT_LE((doc.samples[1].tips[1] - Vec3(-1, 0, 0)).norm(), 1e-12);  // (1,0,0) + Rz(90)(0,2,0)
  EXPECT_LE((doc.samples[2].tips[1] - Vec3(-1, 0, 0)).norm(), 1e-12);  // clamped after the keys
  ASSERT_EQ(doc.samples[1].positions[0].rows(), 1);                    // stride 2 of 2 vertices
  EXPECT_LE((doc.samples[1].positions[0].row(0) - Eigen::RowVector3d(-2, 0, 0)).norm(), 1e-12);
}

}  // namespace
}  // namespace marionette::gltf
