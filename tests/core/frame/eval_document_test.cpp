// EvalDocumentOf over a RigFrameSource: the header, the samples and the stride.
#include "core/frame/eval_document.h"

#include <gtest/gtest.h>

#include "core/base/parallel_for.h"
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

// Samples are evaluated on several threads: 2 threads give the document 1 gives, bit for bit.
TEST(EvalDocumentOf, TwoThreadsGiveTheDocumentOfOne) {
  const rig::Rig rig = ChainWithThreeVertices();
  animation::Clip clip;
  clip.tracks.push_back(
      {.bone = 1,
       .keys = {{.time = 0, .xzx = Vec3(0, 0, 0)}, {.time = 2, .xzx = Vec3(30, 90, 10)}}});
  const RigFrameSource source(rig, clip);
  std::vector<double> times;
  for (int i = 0; i < 200; ++i) times.push_back(i / 100.0);
  io::EvalDocument documents[2];
  for (int threads : {1, 2}) {
    SetThreadCount(threads);
    documents[threads - 1] = EvalDocumentOf(source, {.input = "chain.json", .times = times});
  }
  ASSERT_EQ(documents[1].samples.size(), 200u);
  for (size_t k = 0; k < times.size(); ++k) {
    const io::EvalSample &a = documents[0].samples[k], &b = documents[1].samples[k];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(b.time, times[k]);
    for (size_t i = 0; i < a.bone_transforms.size(); ++i) {
      EXPECT_TRUE(a.bone_transforms[i].matrix() == b.bone_transforms[i].matrix());
    }
    EXPECT_EQ(a.tips, b.tips);
    EXPECT_TRUE(a.positions[0] == b.positions[0]);
  }
}

}  // namespace
}  // namespace marionette::frame
