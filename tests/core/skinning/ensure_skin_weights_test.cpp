#include "core/skinning/ensure_skin_weights.h"

#include <gtest/gtest.h>

#include "tests/support/rig_builders.h"

namespace marionette::skinning {
namespace {

rig::Rig TriangleRig(bool weighted_bone) {
  rig::Rig rig;
  rig.name = "tri";
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0)};
  bones[0].weight_column = weighted_bone ? 0 : -1;
  rig.skeleton = std::move(rig::Skeleton::Create(bones, "tri").value());
  rig.mesh.vertices.resize(3, 3);
  rig.mesh.vertices << 0, 0.1, 0, 1, 0.1, 0, 0.5, 0.3, 0;
  rig.mesh.triangles.resize(1, 3);
  rig.mesh.triangles << 0, 1, 2;
  return rig;
}

TEST(EnsureSkinWeights, ComputesWeightsOnlyWhenMissing) {
  rig::Rig rig = TriangleRig(true);
  std::vector<std::string> notes;
  EXPECT_TRUE(EnsureSkinWeights(&rig, &notes));
  ASSERT_TRUE(rig.has_weights());
  for (int v = 0; v < 3; ++v) EXPECT_EQ(rig.weights.HeaviestBone(v), 0);
  EXPECT_EQ(notes,
            std::vector<std::string>{"tri: computed automatic skin weights (bone heat diffusion)"});
  EXPECT_FALSE(EnsureSkinWeights(&rig, &notes));  // already weighted: untouched
  EXPECT_EQ(notes.size(), 1u);
}

TEST(EnsureSkinWeights, NoWeightedBoneLeavesTheRigAndSaysWhy) {
  rig::Rig rig = TriangleRig(false);
  std::vector<std::string> notes;
  EXPECT_FALSE(EnsureSkinWeights(&rig, &notes));
  EXPECT_FALSE(rig.has_weights());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("no weighted bone"), std::string::npos) << notes[0];
}

}  // namespace
}  // namespace marionette::skinning
