#include "core/rig/skin_weights.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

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

TEST(SkinWeights, FromDenseKeepsEveryNonzeroWeightAsWritten) {
  Eigen::MatrixXd dense(2, 3);
  dense << 1, 1, 2,  // vertex 0: column 2 (bone 0) has weight 2, columns 0/1 weight 1: sum 4
      0, 0, 0;       // vertex 1: no influence
  std::vector<std::string> warnings;
  Result<SkinWeights> w =
      SkinWeights::FromDense(dense, ThreeBonesWithColumns(), "w.dmat", &warnings);
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->max_influences(), 3);
  ASSERT_EQ(w->influence_count(0), 3);
  EXPECT_EQ(w->influence_count(1), 0);
  EXPECT_EQ(w->bones(0)[0], 0);  // bone order, not weight order
  EXPECT_EQ(w->weights(0)[0], 2.0);
  EXPECT_EQ(w->bones(0)[1], 1);
  EXPECT_EQ(w->weights(0)[1], 1.0);
  EXPECT_EQ(w->bones(0)[2], 2);
  EXPECT_EQ(w->weights(0)[2], 1.0);
  EXPECT_EQ(w->HeaviestBone(0), 0);
  EXPECT_EQ(w->HeaviestBone(1), -1);
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_EQ(warnings[0].rfind("w.dmat: row 0: weights sum to 4", 0), 0U) << warnings[0];
}

TEST(SkinWeights, DenseAndSlightlyNegativeRowsAreKeptWithoutPruning) {
  std::vector<Bone> bones;
  for (int i = 0; i < 20; ++i) {
    bones.push_back(testing::MakeBone(i - 1, Vec3(i, 0, 0), 1));
    bones.back().weight_column = i;
  }
  const Skeleton skeleton = std::move(Skeleton::Create(bones, "t").value());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Constant(2, 20, -1e-4);
  dense(0, 3) = 1 + 19e-4;  // sums to 1 exactly as bounded biharmonic weights do
  dense(1, 7) = 0.5;        // sums to 0.4981: off by more than the tolerance
  std::vector<std::string> warnings;
  Result<SkinWeights> w = SkinWeights::FromDense(dense, skeleton, "bbw.dmat", &warnings);
  ASSERT_TRUE(w.ok()) << w.error().message;
  EXPECT_EQ(w->max_influences(), 20);
  for (int v = 0; v < 2; ++v) {
    ASSERT_EQ(w->influence_count(v), 20);
    for (int k = 0; k < 20; ++k) {
      EXPECT_EQ(w->bones(v)[static_cast<size_t>(k)], k);
      EXPECT_EQ(w->weights(v)[static_cast<size_t>(k)], dense(v, k));  // bit for bit
    }
  }
  EXPECT_EQ(w->ToDense(skeleton), dense);
  ASSERT_EQ(warnings.size(), 1U);  // one warning, naming the first row off
  EXPECT_EQ(warnings[0].rfind("bbw.dmat: row 1: weights sum to 0.498", 0), 0U) << warnings[0];
  EXPECT_NE(warnings[0].find("1 rows differ"), std::string::npos) << warnings[0];
}

TEST(SkinWeights, FromSparseRenormalisesAndDropsEmptySlots) {
  const SkinWeights w = SkinWeights::FromSparse(2, 3, {4, 2, 0, 1, 0, 0}, {3, 1, 0, 0, 0, 0});
  ASSERT_EQ(w.influence_count(0), 2);
  EXPECT_EQ(w.bones(0)[0], 4);
  EXPECT_EQ(w.weights(0)[0], 0.75);
  EXPECT_EQ(w.weights(0)[1], 0.25);
  EXPECT_EQ(w.influence_count(1), 0);  // all zero: no influence
  EXPECT_EQ(w.max_influences(), 2);
  EXPECT_EQ(w.offsets(), (std::vector<int32_t>{0, 2, 2}));
}

TEST(SkinWeights, RejectsMissingColumnNaNAndInfinity) {
  Eigen::MatrixXd two_columns = Eigen::MatrixXd::Ones(1, 2);
  Result<SkinWeights> missing =
      SkinWeights::FromDense(two_columns, ThreeBonesWithColumns(), "w.dmat");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find(
                "w.dmat: bones[0]: weight_id 2 but the weight matrix has only 2 columns"),
            std::string::npos)
      << missing.error().message;

  Eigen::MatrixXd dense = Eigen::MatrixXd::Ones(2, 3) / 3;
  dense(1, 1) = -0.5;
  EXPECT_TRUE(SkinWeights::FromDense(dense, ThreeBonesWithColumns(), "w.dmat").ok());
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    dense(1, 1) = bad;
    Result<SkinWeights> r = SkinWeights::FromDense(dense, ThreeBonesWithColumns(), "w.dmat");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, "w.dmat: row 1, column 1: weight is not a finite number");
  }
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
