#include "core/skinning/linear_blend_skinning.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/io/seed_rig_reader.h"
#include "core/kinematics/euler_angles_to_transform.h"
#include "core/kinematics/forward_kinematics.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::skinning {
namespace {

AffineList Transforms(const rig::Skeleton& s, const std::vector<Vec3>& xzx) {
  AffineList t;
  kinematics::ForwardKinematics(s, kinematics::PoseFromEulerAngles(xzx), &t);
  return t;
}

std::vector<Vec3> RandomAngles(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> angle(-120, 120);
  std::vector<Vec3> xzx(static_cast<size_t>(n));
  for (Vec3& a : xzx) a = Vec3(angle(*rng), angle(*rng), angle(*rng));
  return xzx;
}

TEST(LinearBlendSkinning, TwoBoneBlendByHand) {
  // Vertex (1.5, 0, 0) weighted 1/4 to bone 0 (at rest) and 3/4 to bone 1 bent 90° about z at
  // (1,0,0): T1 v = (1,0,0) + Rz90 (0.5,0,0) = (1, 0.5, 0), so v' = ¼ (1.5,0,0) + ¾ (1,0.5,0)
  // = (1.125, 0.375, 0). The normal (0,0,1) is unchanged by rotations about z.
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const rig::SkinWeights weights = rig::SkinWeights::FromSparse(1, 2, {0, 1}, {0.25, 0.75});
  MatX3d rest(1, 3), normals(1, 3), out, out_normals;
  rest << 1.5, 0, 0;
  normals << 0, 0, 1;
  LinearBlendSkinning(rest, normals, weights, Transforms(chain, {Vec3::Zero(), Vec3(0, 90, 0)}),
                      &out, &out_normals);
  EXPECT_NEAR((out.row(0) - Eigen::RowVector3d(1.125, 0.375, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((out_normals.row(0) - Eigen::RowVector3d(0, 0, 1)).norm(), 0, 1e-15);
}

TEST(LinearBlendSkinning, VertexWithoutInfluenceStaysAtRest) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const rig::SkinWeights weights = rig::SkinWeights::FromSparse(1, 1, {1}, {0.0});
  MatX3d rest(1, 3), out, unused;
  rest << 0.3, 0.2, 0.1;
  LinearBlendSkinning(rest, MatX3d(), weights,
                      Transforms(chain, {Vec3(10, 20, 30), Vec3(0, 90, 0)}), &out, &unused);
  EXPECT_EQ(out.row(0), rest.row(0));
}

TEST(LinearBlendSkinning, WithoutWeightsTheMeshStaysAtRest) {
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  MatX3d rest(2, 3), normals(2, 3), out, out_normals;
  rest << 0.3, 0.2, 0.1, 1.5, 0, 0;
  normals << 0, 0, 1, 0, 1, 0;
  LinearBlendSkinning(rest, normals, rig::SkinWeights(),
                      Transforms(chain, {Vec3(10, 20, 30), Vec3(0, 90, 0)}), &out, &out_normals);
  EXPECT_EQ(out, rest);
  EXPECT_EQ(out_normals, normals);
}

struct RandomSkin {
  rig::Skeleton skeleton = testing::MakeChain(5, 0.4);
  MatX3d positions, normals;
  rig::SkinWeights weights;
};

RandomSkin MakeRandomSkin(int vertices, int slots, std::mt19937* rng) {
  RandomSkin skin;
  std::uniform_real_distribution<double> coordinate(-1, 2), unit(0, 1);
  std::uniform_int_distribution<int> bone(0, skin.skeleton.size() - 1);
  skin.positions.resize(vertices, 3);
  skin.normals.resize(vertices, 3);
  std::vector<int32_t> ids;
  std::vector<double> w;
  for (int v = 0; v < vertices; ++v) {
    skin.positions.row(v) << coordinate(*rng), coordinate(*rng), coordinate(*rng);
    skin.normals.row(v) = Eigen::RowVector3d(unit(*rng) - 0.5, unit(*rng) - 0.5, 0.3).normalized();
    for (int k = 0; k < slots; ++k) {
      ids.push_back(bone(*rng));
      w.push_back(unit(*rng) + 0.01);
    }
  }
  skin.weights = rig::SkinWeights::FromSparse(vertices, slots, std::move(ids), std::move(w));
  return skin;
}

TEST(LinearBlendSkinning, RestPoseGivesRestMesh) {
  std::mt19937 rng(5);
  const RandomSkin skin = MakeRandomSkin(200, 4, &rng);
  MatX3d out, out_normals;
  LinearBlendSkinning(skin.positions, skin.normals, skin.weights,
                      Transforms(skin.skeleton, std::vector<Vec3>(5, Vec3::Zero())), &out,
                      &out_normals);
  EXPECT_LE((out - skin.positions).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((out_normals - skin.normals).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(LinearBlendSkinning, EqualsWeightedSumOfTransformedVerticesAndNormalsStayUnit) {
  std::mt19937 rng(9);
  const RandomSkin skin = MakeRandomSkin(300, 3, &rng);
  const AffineList t = Transforms(skin.skeleton, RandomAngles(5, &rng));
  MatX3d out, out_normals;
  LinearBlendSkinning(skin.positions, skin.normals, skin.weights, t, &out, &out_normals);
  for (int v = 0; v < 300; ++v) {
    Vec3 expected = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const size_t slot = static_cast<size_t>(k);
      expected +=
          skin.weights.weights(v)[slot] *
          (t[static_cast<size_t>(skin.weights.bones(v)[slot])] * Vec3(skin.positions.row(v)));
    }
    EXPECT_NEAR((Vec3(out.row(v)) - expected).norm(), 0, 1e-13) << "vertex " << v;
    EXPECT_NEAR(out_normals.row(v).norm(), 1.0, 1e-13);
  }
}

// Rows of different lengths (0 to 5 influences, negative weights, sums off 1) take the variable
// path; each vertex must still be exactly Σ w T v as written (and a vertex without influences
// its rest position).
TEST(LinearBlendSkinning, EveryStoredWeightCountsWhateverTheRowLength) {
  std::mt19937 rng(21);
  RandomSkin skin = MakeRandomSkin(200, 1, &rng);
  std::vector<rig::Bone> bones(skin.skeleton.bones().begin(), skin.skeleton.bones().end());
  for (int i = 0; i < 5; ++i) bones[static_cast<size_t>(i)].weight_column = i;
  skin.skeleton = std::move(rig::Skeleton::Create(std::move(bones), "chain").value());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(200, 5);
  std::uniform_real_distribution<double> weight(-0.2, 1.0);
  for (int v = 0; v < 200; ++v) {
    for (int b = 0; b < v % 6; ++b) dense(v, (v + b) % 5) = weight(rng);
  }
  const Result<rig::SkinWeights> w = rig::SkinWeights::FromDense(dense, skin.skeleton, "mixed");
  ASSERT_TRUE(w.ok()) << w.error().message;
  ASSERT_EQ(w->uniform_influences(), 0);
  const AffineList t = Transforms(skin.skeleton, RandomAngles(5, &rng));
  MatX3d out, out_normals;
  LinearBlendSkinning(skin.positions, skin.normals, *w, t, &out, &out_normals);
  double worst = 0;
  for (int v = 0; v < 200; ++v) {
    const Vec3 rest = skin.positions.row(v).transpose();
    Vec3 expected = w->influence_count(v) == 0 ? rest : Vec3::Zero();
    for (int b = 0; b < 5; ++b) expected += dense(v, b) * (t[static_cast<size_t>(b)] * rest);
    worst = std::max(worst, (Vec3(out.row(v)) - expected).norm());
  }
  std::printf("rows of 0 to 5 influences: worst |LBS - sum| %.3g\n", worst);
  EXPECT_LE(worst, 1e-13);
}

TEST(LinearBlendSkinning, RigidWeightsMoveVerticesRigidly) {
  // Every vertex fully bound to one bone: distances between vertices of the same bone are kept.
  std::mt19937 rng(13);
  RandomSkin skin = MakeRandomSkin(100, 1, &rng);
  const AffineList t = Transforms(skin.skeleton, RandomAngles(5, &rng));
  MatX3d out, out_normals;
  LinearBlendSkinning(skin.positions, skin.normals, skin.weights, t, &out, &out_normals);
  for (int a = 0; a < 100; ++a) {
    const int bone = skin.weights.bones(a)[0];
    EXPECT_NEAR(
        (Vec3(out.row(a)) - t[static_cast<size_t>(bone)] * Vec3(skin.positions.row(a))).norm(), 0,
        1e-13);
    for (int b = a + 1; b < 100; ++b) {
      if (skin.weights.bones(b)[0] != bone) continue;
      EXPECT_NEAR((out.row(a) - out.row(b)).norm(),
                  (skin.positions.row(a) - skin.positions.row(b)).norm(), 1e-12);
    }
  }
}

TEST(LinearBlendSkinning, SeedRigsAtRestGiveRestMesh) {
  int checked = 0;
  for (const char* name : {"robot-arm", "ikea-lamp"}) {
    const std::string path = std::string("seed-rigs/") + name + ".json";
    if (!testing::HasSharedData(path)) continue;
    Result<io::RigFile> seed = io::ReadSeedRig(testing::SharedDataPath(path));
    ASSERT_TRUE(seed.ok()) << seed.error().message;
    const rig::Rig& rig = seed->rig;
    MatX3d out, out_normals;
    LinearBlendSkinning(
        rig.mesh.vertices, rig.mesh.normals, rig.weights,
        Transforms(rig.skeleton,
                   std::vector<Vec3>(static_cast<size_t>(rig.skeleton.size()), Vec3::Zero())),
        &out, &out_normals);
    EXPECT_LE((out - rig.mesh.vertices).cwiseAbs().maxCoeff(), 1e-12 * rig.skeleton.RestSize());
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "shared seed rigs not found";
}

}  // namespace
}  // namespace marionette::skinning
