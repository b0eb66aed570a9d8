#include "core/skinning/packed_skin.h"

#include <gtest/gtest.h>

namespace marionette::skinning {
namespace {

// 10 vertices (a full block and 2 more): vertex v has v % 4 influences on bones v, v + 1, …
// (weights as given, renormalised by FromSparse). A block's slots are its vertices' most,
// shorter vertices are padded with bone 0 and weight 0, and a vertex without influence has rest
// weight 1.
TEST(PackedSkin, BlocksHoldTheMostInfluencesOfTheirVerticesAndPadTheOthers) {
  const int count = kSkinBlock + 2;
  std::vector<int32_t> bones;
  std::vector<double> weights;
  for (int v = 0; v < count; ++v) {
    for (int k = 0; k < 3; ++k) {
      bones.push_back(v + k);
      weights.push_back(k < v % 4 ? 1.0 : 0.0);
    }
  }
  const rig::SkinWeights w = rig::SkinWeights::FromSparse(count, 3, bones, weights);
  const PackedSkin s = PackSkin(MatX3d::Zero(count, 3), MatX3d(0, 3), w);
  ASSERT_EQ(s.block_count(), 2);
  // The second block: vertex 8 has no influence, vertex 9 one: one slot.
  EXPECT_EQ(s.slots, (std::vector<int32_t>{3, 1}));
  EXPECT_EQ(s.first, (std::vector<int32_t>{0, 3 * kSkinBlock, 3 * kSkinBlock + kSkinBlock}));
  EXPECT_EQ(s.rest_weight.size(), 2u * kSkinBlock);  // the second block padded to 8 lanes
  EXPECT_EQ(s.bone_count, 10);  // the largest bone weighted: 9 (vertices 7 and 9)
  // Vertex 2 (2 influences): bones 2, 3 with ½ each, then padding.
  EXPECT_EQ(std::vector<int32_t>(s.bones.begin() + 6, s.bones.begin() + 9),
            (std::vector<int32_t>{2, 3, 0}));
  EXPECT_EQ(std::vector<float>(s.weights.begin() + 6, s.weights.begin() + 9),
            (std::vector<float>{0.5f, 0.5f, 0.0f}));
  // Each slot's byte offset into a table of AffineF (64 bytes each).
  ASSERT_EQ(s.offsets.size(), s.bones.size());
  EXPECT_EQ(std::vector<int32_t>(s.offsets.begin() + 6, s.offsets.begin() + 9),
            (std::vector<int32_t>{128, 192, 0}));
  EXPECT_EQ(s.rest_weight[0], 1.0f);  // vertex 0: 0 influences
  EXPECT_EQ(s.rest_weight[4], 1.0f);
  EXPECT_EQ(s.rest_weight[8], 1.0f);
  EXPECT_EQ(s.rest_weight[9], 0.0f);
  EXPECT_FALSE(s.has_normals());
}

}  // namespace
}  // namespace marionette::skinning
