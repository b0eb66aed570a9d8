#include "core/skinning/linear_blend_skinning_f.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "core/base/parallel_for.h"
#include "core/edit/open_rig_file.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/skinning/dual_quaternion_skinning_f.h"
#include "core/skinning/linear_blend_skinning.h"
#include "tests/support/dense_rig.h"
#include "tests/support/float_contract.h"
#include "tests/support/shared_rigs.h"

namespace marionette::skinning {
namespace {

// Bone 0 the identity; bone 1 a quarter turn about z then a shift by (1, 0, 0).
AffineList TwoBones() {
  Affine turned = Affine::Identity();
  turned.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  turned.translation() = Vec3(1, 0, 0);
  return {Affine::Identity(), turned};
}

// p = (1, 0, 0) half on each bone: ½ p + ½ (R p + t) = ½ (1, 0, 0) + ½ (1, 1, 0) = (1, ½, 0); the
// normal (1, 0, 0) blends to (½, ½, 0), unit (1/√2, 1/√2, 0).
TEST(LinearBlendSkinningF, HalfOnEachOfTwoBonesGivesTheHandDerivedVertex) {
  MatX3d rest(1, 3), normals(1, 3);
  rest << 1, 0, 0;
  normals << 1, 0, 0;
  const rig::SkinWeights w = rig::SkinWeights::FromSparse(1, 2, {0, 1}, {0.5, 0.5});
  MatX3f p, n;
  LinearBlendSkinningF(PackSkin(rest, normals, w), ToAffineF(TwoBones()), &p, &n);
  EXPECT_NEAR(p(0, 0), 1.0f, 1e-7);
  EXPECT_NEAR(p(0, 1), 0.5f, 1e-7);
  EXPECT_NEAR(p(0, 2), 0.0f, 1e-7);
  EXPECT_NEAR(n(0, 0), 1 / std::sqrt(2.0), 1e-7);
  EXPECT_NEAR(n(0, 1), 1 / std::sqrt(2.0), 1e-7);
  EXPECT_NEAR(n(0, 2), 0.0f, 1e-7);
}

// A vertex whose weights sum to 0 has no influence and keeps its rest position and normal; so does
// every vertex of a mesh without weights.
TEST(LinearBlendSkinningF, VerticesWithoutInfluenceKeepTheirRestPositionAndNormal) {
  MatX3d rest(2, 3), normals(2, 3);
  rest << 0.25, -2, 3, 1, 0, 0;
  normals << 0, 0, 1, 1, 0, 0;
  const rig::SkinWeights w = rig::SkinWeights::FromSparse(2, 1, {1, 1}, {0, 1});
  MatX3f p, n;
  LinearBlendSkinningF(PackSkin(rest, normals, w), ToAffineF(TwoBones()), &p, &n);
  EXPECT_EQ(p.row(0), rest.row(0).cast<float>());
  EXPECT_EQ(n.row(0), normals.row(0).cast<float>());
  EXPECT_NEAR(p(1, 1), 1.0f, 1e-7);  // the other follows bone 1: R (1, 0, 0) + t = (1, 1, 0)
  LinearBlendSkinningF(PackSkin(rest, normals, rig::SkinWeights{}), AffineFList{}, &p, &n);
  EXPECT_EQ(p, rest.cast<float>());
  EXPECT_EQ(n, normals.cast<float>());
}

// The ranged form writes the rows of its blocks and no other.
TEST(LinearBlendSkinningF, TheBlockRangeWritesOnlyItsVertices) {
  const int count = 2 * kSkinBlock + 3;
  MatX3d rest = MatX3d::Random(count, 3), normals = MatX3d::Random(count, 3);
  std::vector<int32_t> bones(static_cast<size_t>(count), 1);
  const rig::SkinWeights w =
      rig::SkinWeights::FromSparse(count, 1, bones, std::vector<double>(bones.size(), 1.0));
  const PackedSkin skin = PackSkin(rest, normals, w);
  ASSERT_EQ(skin.block_count(), 3);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  MatX3f p = MatX3f::Constant(count, 3, nan), n = MatX3f::Constant(count, 3, nan);
  LinearBlendSkinningBlocksF(skin, ToAffineF(TwoBones()), 1, 2, &p, &n);
  for (int v = 0; v < count; ++v) {
    const bool inside = v >= kSkinBlock && v < 2 * kSkinBlock;
    EXPECT_EQ(std::isnan(p(v, 0)), !inside) << v;
    EXPECT_EQ(std::isnan(n(v, 2)), !inside) << v;
  }
}

// Random meshes with 0 to 9 influences per vertex (negative weights too, rows not summing to 1,
// as DMAT files may have) in random affine poses: within the contract of the double kernel.
TEST(LinearBlendSkinningF, MatchesTheDoubleKernelWithinItsContract) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  const int count = 1003, bone_count = 30;  // a short last block
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(count, bone_count);
  for (int v = 0; v < count; ++v) {
    for (int k = 0; k < v % 10; ++k) dense(v, (v * 7 + k * 3) % bone_count) = unit(rng) + 0.3;
  }
  std::vector<rig::Bone> list(bone_count);
  for (int b = 0; b < bone_count; ++b) list[static_cast<size_t>(b)].weight_column = b;
  for (int b = 1; b < bone_count; ++b) list[static_cast<size_t>(b)].parent = 0;
  const rig::Skeleton skeleton = rig::Skeleton::Create(std::move(list), "random").value();
  const rig::SkinWeights w = rig::SkinWeights::FromDense(dense, skeleton, "random").value();
  const MatX3d rest = 3 * MatX3d::Random(count, 3);
  MatX3d normals = MatX3d::Random(count, 3);
  normals.rowwise().normalize();
  AffineList transforms;
  for (int b = 0; b < bone_count; ++b) {
    Affine t = Affine::Identity();
    t.linear() = Eigen::Matrix3d::Random() + Mat3::Identity();
    t.translation() = 2 * Vec3::Random();
    transforms.push_back(t);
  }
  MatX3d p, n;
  MatX3f pf, nf;
  LinearBlendSkinning(rest, normals, w, transforms, &p, &n);
  LinearBlendSkinningF(PackSkin(rest, normals, w), ToAffineF(transforms), &pf, &nf);
  EXPECT_LE(testing::PositionErrorPerExtent(rest, p, pf), 1e-6);
  EXPECT_LE(testing::ScaledNormalError(normals, w, transforms, n, nf), 1e-6);
}

// Every shared rig (seed rigs and glTF samples), 5 random poses each: LBS and DQS in float
// within the contract of the double kernels, and DQS falling back to LBS on the same number of
// vertices.
TEST(FloatSkinningOnSharedRigs, EveryRigIsWithinTheContract) {
  const std::vector<std::string> files = testing::SharedRigFiles();
  if (files.empty()) GTEST_SKIP() << "shared rigs not found";
  int rigs = 0;
  for (const std::string& path : files) {
    Result<io::RigFile> file = edit::OpenRigFile(path);
    if (!file.ok()) {  // a sample with nothing to skin (InterpolationTest: no skin)
      std::printf("%-60s not a rig: %s\n", path.c_str(), file.error().message.c_str());
      continue;
    }
    ++rigs;
    const testing::FloatSkinningErrors e = testing::MeasureFloatSkinning(file->rig, 5, 11);
    std::printf(
        "%-60s %6d vertices: LBS %.3g / %.3g, DQS %.3g / %.3g (position per extent / normal)\n",
        path.c_str(), static_cast<int>(file->rig.mesh.vertices.rows()), e.lbs_position,
        e.lbs_normal, e.dqs_position, e.dqs_normal);
    EXPECT_LE(e.lbs_position, 1e-6) << path;
    EXPECT_LE(e.lbs_normal, 1e-6) << path;
    EXPECT_LE(e.dqs_position, 1e-6) << path;
    EXPECT_LE(e.dqs_normal, 1e-6) << path;
    EXPECT_EQ(e.dqs_fallbacks_f, e.dqs_fallbacks) << path;
  }
  EXPECT_GE(rigs, 8);  // 3 seed rigs and at least 5 skinned glTF samples
}

// Above kParallelSkinningVertices the kernels split the mesh over threads: on 2 threads the
// double and float LBS and the float DQS give the same bits as on 1.
TEST(ParallelSkinning, TwoThreadsGiveTheBitsOfOne) {
  const rig::Rig rig = testing::MakeDenseRig(6, 300, 200, 3);  // 60 000 vertices
  ASSERT_GT(rig.mesh.vertices.rows(), kParallelSkinningVertices);
  std::vector<Vec3> xzx(static_cast<size_t>(rig.skeleton.size()), Vec3(20, 35, -10));
  const AffineList t = kinematics::PosedTransforms(rig.skeleton, xzx);
  const AffineFList tf = ToAffineF(t);
  const PackedSkin skin = PackSkin(rig.mesh.vertices, rig.mesh.normals, rig.weights);
  MatX3d p[2], n[2];
  MatX3f pf[2], nf[2], qf[2], mf[2];
  int fallbacks[2] = {};
  for (int threads : {1, 2}) {
    SetThreadCount(threads);
    const int i = threads - 1;
    LinearBlendSkinning(rig.mesh.vertices, rig.mesh.normals, rig.weights, t, &p[i], &n[i]);
    LinearBlendSkinningF(skin, tf, &pf[i], &nf[i]);
    fallbacks[i] = DualQuaternionSkinningF(skin, tf, &qf[i], &mf[i]);
  }
  EXPECT_TRUE(p[0] == p[1] && n[0] == n[1]);
  EXPECT_TRUE(pf[0] == pf[1] && nf[0] == nf[1]);
  EXPECT_TRUE(qf[0] == qf[1] && mf[0] == mf[1]);
  EXPECT_EQ(fallbacks[0], fallbacks[1]);
}

}  // namespace
}  // namespace marionette::skinning
