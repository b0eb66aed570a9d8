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

}  // namespace
}  // namespace marionette::rig
