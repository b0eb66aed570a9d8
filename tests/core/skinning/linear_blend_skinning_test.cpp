#include "core/skinning/linear_blend_skinning.h"

#include <gtest/gtest.h>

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
    Result<io::SeedRig> seed = io::ReadSeedRig(testing::SharedDataPath(path));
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
