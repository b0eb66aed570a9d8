#include "core/rig/skin_weights.h"

#include <gtest/gtest.h>

#include <limits>

#include "tests/support/rig_builders.h"

namespace marionette::rig {
namespace {

Skeleton ThreeBonesWithColumns() {
  std::vector<Bone> bones;
  for (int i = 0; i < 3; ++i) {
    bones.push_back(testing::MakeBone(i - 1, Vec3(i, 0, 0), 1));
    bones.back().weight_column = 2 - i;  // bone 0 -> column 2, bone 2 -> column 0
  }
  return std::move(Skeleton::Create(bones, "t").value());
}

TEST(SkinWeights, FromDenseMapsColumnsToBonesAndNormalises) {
  Eigen::MatrixXd dense(2, 3);
  dense << 1, 1, 2,  // vertex 0: column 2 (bone 0) has weight 2, columns 0/1 weight 1
      0, 0, 0;       // vertex 1: no influence
  Result<SkinWeights> w = SkinWeights::FromDense(dense, ThreeBonesWithColumns(), "w.dmat");
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->influences_per_vertex(), 3);
  EXPECT_EQ(w->bones(0)[0], 0);
  EXPECT_DOUBLE_EQ(w->weights(0)[0], 0.5);
  EXPECT_EQ(w->bones(0)[1], 1);  // tie between bones 1 and 2: lower index first
  EXPECT_DOUBLE_EQ(w->weights(0)[1], 0.25);
  EXPECT_DOUBLE_EQ(w->weights(0)[2], 0.25);
  EXPECT_EQ(w->HeaviestBone(0), 0);
  EXPECT_EQ(w->HeaviestBone(1), -1);
  EXPECT_DOUBLE_EQ(w->weights(1)[0] + w->weights(1)[1] + w->weights(1)[2], 0.0);
}

TEST(SkinWeights, PrunesToTheLargestInfluencesAndRenormalises) {
  std::vector<Bone> bones;
  for (int i = 0; i < 10; ++i) {
    bones.push_back(testing::MakeBone(i - 1, Vec3(i, 0, 0), 1));
    bones.back().weight_column = i;
  }
  const Skeleton skeleton = std::move(Skeleton::Create(bones, "t").value());
  Eigen::MatrixXd dense(1, 10);
  dense << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10;
  Result<SkinWeights> w = SkinWeights::FromDense(dense, skeleton, "w.dmat");
  ASSERT_TRUE(w.ok());
  ASSERT_EQ(w->influences_per_vertex(), kMaxInfluences);
  double sum = 0;
  for (int k = 0; k < kMaxInfluences; ++k) {
    EXPECT_EQ(w->bones(0)[static_cast<size_t>(k)], 9 - k);  // bones 9..2 kept, 1 and 0 pruned
    sum += w->weights(0)[static_cast<size_t>(k)];
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(w->weights(0)[0], 10.0 / 52.0);  // 52 = 10 + 9 + ... + 3
}

TEST(SkinWeights, RejectsMissingColumnNegativeAndNaN) {
  Eigen::MatrixXd two_columns = Eigen::MatrixXd::Ones(1, 2);
  Result<SkinWeights> missing =
      SkinWeights::FromDense(two_columns, ThreeBonesWithColumns(), "w.dmat");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find(
                "w.dmat: bones[0]: weight_id 2 but the weight matrix has only 2 columns"),
            std::string::npos)
      << missing.error().message;

  Eigen::MatrixXd dense = Eigen::MatrixXd::Ones(2, 3);
  dense(1, 1) = -0.5;
  Result<SkinWeights> negative = SkinWeights::FromDense(dense, ThreeBonesWithColumns(), "w.dmat");
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().message.find("row 1, column 1: negative weight"), std::string::npos);

  dense(1, 1) = std::numeric_limits<double>::quiet_NaN();
  Result<SkinWeights> nan = SkinWeights::FromDense(dense, ThreeBonesWithColumns(), "w.dmat");
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("not a finite number"), std::string::npos);
}

TEST(SkinWeights, ToDensePutsEachBoneWeightInItsColumn) {
  // Vertex 0: bone 2 (column 0) 0.25, bone 1 (column 1) 0.75; vertex 1: bone 0 (column 2) alone,
  // its unused slot also names bone 0 (weight 0), which must not clear column 2.
  const SkinWeights w = SkinWeights::FromSparse(3, 2, {2, 1, 0, 0, 0, 0}, {0.25, 0.75, 1, 0, 0, 0});
  const Eigen::MatrixXd dense = w.ToDense(ThreeBonesWithColumns());
  Eigen::MatrixXd expected(3, 3);
  expected << 0.25, 0.75, 0,  // vertex 0
      0, 0, 1,                // vertex 1
      0, 0, 0;                // vertex 2: no influence
  EXPECT_EQ(dense, expected);

  const Result<SkinWeights> back = SkinWeights::FromDense(dense, ThreeBonesWithColumns(), "w");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->ToDense(ThreeBonesWithColumns()), expected);
}

TEST(SkinWeights, ToDenseHasOneColumnPastTheLargestAndDropsBonesWithout) {
  std::vector<Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1),
                             testing::MakeBone(0, Vec3(1, 0, 0), 1)};
  bones[1].weight_column = 3;  // bone 0 has no column
  const Skeleton skeleton = std::move(Skeleton::Create(bones, "t").value());
  const SkinWeights w = SkinWeights::FromSparse(2, 2, {0, 1, 1, 0}, {0.5, 0.5, 1, 0});
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(2, 4);
  expected(0, 3) = 0.5;
  expected(1, 3) = 1;
  EXPECT_EQ(w.ToDense(skeleton), expected);

  const Eigen::MatrixXd none = w.ToDense(testing::MakeChain(2, 1));  // no bone has a column
  EXPECT_EQ(none.rows(), 2);
  EXPECT_EQ(none.cols(), 0);
  EXPECT_EQ(SkinWeights().ToDense(skeleton).size(), 0);
}

}  // namespace
}  // namespace marionette::rig
