// EvalDocumentOf over a RigFrameSource: the header, the samples and the stride.
#include "core/frame/eval_document.h"

#include <gtest/gtest.h>

#include "core/frame/rig_frame_source.h"
#include "tests/support/rig_builders.h"

namespace marionette::frame {
namespace {

rig::Rig ChainWithThreeVertices() {
  rig::Rig rig = testing::MakeChainRig(2, 1.0);
  rig.mesh.vertices = MatX3d(3, 3);
  rig.mesh.vertices << 0.5, 0, 0, 1.5, 0, 0, 2, 0, 0;
  rig.weights = rig::SkinWeights::FromSparse(3, 1, {0, 1, 1}, {1.0, 1.0, 1.0});
  return rig;
}

TEST(EvalDocumentOf, ListsBonesAndTheMeshAndSamplesEachTime) {
  const rig::Rig rig = ChainWithThreeVertices();
  animation::Clip clip;
  clip.tracks.push_back({.bone = 1, .keys = {{.time = 0, .xzx = Vec3(0, 90, 0)}}});
  const RigFrameSource source(rig, clip);
  const io::EvalDocument document =
      EvalDocumentOf(source, {.input = "chain.json", .times = {0.0, 2.0}, .stride = 2});
  EXPECT_EQ(document.input, "chain.json");
  ASSERT_EQ(document.bones.size(), 2u);
  EXPECT_EQ(document.bones[1].parent, 0);
  ASSERT_EQ(document.meshes.size(), 1u);
  EXPECT_EQ(document.meshes[0].name, "chain");
  EXPECT_EQ(document.meshes[0].vertex_count, 3);
  ASSERT_EQ(document.samples.size(), 2u);
  EXPECT_FALSE(document.samples[0].rest);
  EXPECT_EQ(document.samples[1].time, 2.0);
  // Bone 1 bends 90° about z at its tail (1, 0, 0): vertex 2 (2, 0, 0) goes to (1, 1, 0). With
  // stride 2, vertices 0 and 2 are written.
  const MatX3d& positions = document.samples[1].positions[0];
  ASSERT_EQ(positions.rows(), 2);
  EXPECT_NEAR((positions.row(0) - Eigen::RowVector3d(0.5, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((positions.row(1) - Eigen::RowVector3d(1, 1, 0)).norm(), 0, 1e-12);
}

TEST(EvalDocumentOf, NoTimesGiveOneRestSampleOrTheGivenPose) {
  const rig::Rig rig = ChainWithThreeVertices();
  const animation::Clip clip;
  const io::EvalDocument rest = EvalDocumentOf(RigFrameSource(rig, clip), {.with_vertices = false});
  ASSERT_EQ(rest.samples.size(), 1u);
  EXPECT_TRUE(rest.samples[0].rest);
  EXPECT_TRUE(rest.samples[0].positions.empty());
  EXPECT_NEAR((rest.samples[0].tips[1] - Vec3(2, 0, 0)).norm(), 0, 1e-12);
  const RigFrameSource posed(rig, clip, {Vec3(0, 90, 0), Vec3::Zero()});
  const io::EvalDocument document = EvalDocumentOf(posed, {.with_vertices = false});
  EXPECT_NEAR((document.samples[0].tips[1] - Vec3(0, 2, 0)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace marionette::frame
