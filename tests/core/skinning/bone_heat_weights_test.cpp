#include "core/skinning/bone_heat_weights.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/base/parallel_for.h"
#include "core/io/seed_rig_reader.h"
#include "core/skinning/linear_blend_skinning.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::skinning {
namespace {

// An open tube of radius 0.2 along x from 0 to 2: 41 rings of 16 vertices.
rig::Mesh Tube() {
  const int rings = 41, around = 16;
  rig::Mesh mesh;
  mesh.vertices.resize(rings * around, 3);
  for (int r = 0; r < rings; ++r) {
    for (int a = 0; a < around; ++a) {
      const double angle = 2 * std::numbers::pi * a / around;
      mesh.vertices.row(r * around + a) << 2.0 * r / (rings - 1), 0.2 * std::cos(angle),
          0.2 * std::sin(angle);
    }
  }
  mesh.triangles.resize(2 * (rings - 1) * around, 3);
  int f = 0;
  for (int r = 0; r + 1 < rings; ++r) {
    for (int a = 0; a < around; ++a) {
      const int i = r * around + a, j = r * around + (a + 1) % around;
      mesh.triangles.row(f++) << i, j, j + around;
      mesh.triangles.row(f++) << i, j + around, i + around;
    }
  }
  mesh.normals = rig::ComputeVertexNormals(mesh.vertices, mesh.triangles);
  return mesh;
}

rig::Skeleton WeightedChain() {
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0),
                                  testing::MakeBone(0, Vec3(1, 0, 0), 1.0)};
  bones[0].weight_column = 0;
  bones[1].weight_column = 1;
  return std::move(rig::Skeleton::Create(bones, "chain").value());
}

double WeightOf(const rig::SkinWeights& w, int v, int bone) {
  double total = 0;
  for (int k = 0; k < w.influence_count(v); ++k) {
    if (w.bones(v)[static_cast<size_t>(k)] == bone) total += w.weights(v)[static_cast<size_t>(k)];
  }
  return total;
}

void ExpectValidWeights(const rig::SkinWeights& w, int vertex_count) {
  ASSERT_EQ(w.vertex_count(), vertex_count);
  ASSERT_LE(w.max_influences(), rig::kMaxInfluences);
  for (int v = 0; v < vertex_count; ++v) {
    double sum = 0;
    for (double x : w.weights(v)) {
      ASSERT_TRUE(std::isfinite(x));
      ASSERT_GE(x, 0.0);
      ASSERT_LE(x, 1.0 + 1e-12);
      sum += x;
    }
    ASSERT_NEAR(sum, 1.0, 1e-12) << "vertex " << v;
  }
}

TEST(BoneHeatWeights, TubeWeightsFadeSmoothlyAcrossTheJoint) {
  const rig::Mesh tube = Tube();
  Result<rig::SkinWeights> w = BoneHeatWeights(tube, WeightedChain());
  ASSERT_TRUE(w.ok()) << w.error().message;
  ExpectValidWeights(*w, tube.vertex_count());
  // Along the tube bone 1's weight rises monotonically from ~0 at x = 0 to ~1 at x = 2, and is
  // one half at the joint by symmetry.
  double previous = -1;
  for (int r = 0; r < 41; ++r) {
    const double w1 = WeightOf(*w, r * 16, 1);
    EXPECT_GE(w1, previous - 1e-9) << "ring " << r;
    previous = w1;
  }
  EXPECT_LT(WeightOf(*w, 0, 1), 0.05);
  EXPECT_GT(WeightOf(*w, 40 * 16, 1), 0.95);
  EXPECT_NEAR(WeightOf(*w, 20 * 16, 1), 0.5, 0.02);
  EXPECT_GT(WeightOf(*w, 22 * 16, 1) - WeightOf(*w, 18 * 16, 1), 0.1);  // a blend, not a step
}

TEST(BoneHeatWeights, DisconnectedPartsAndLooseVerticesGetWeights) {
  rig::Mesh tube = Tube();
  const Eigen::Index n = tube.vertices.rows();
  rig::Mesh two;
  two.vertices.resize(2 * n + 1, 3);
  two.vertices << tube.vertices, tube.vertices.rowwise() + Eigen::RowVector3d(0, 5, 0),
      Eigen::RowVector3d(1.9, 0, 0);  // a second, far tube and one vertex on no triangle
  two.triangles.resize(2 * tube.triangles.rows(), 3);
  two.triangles << tube.triangles, tube.triangles.array() + static_cast<int>(n);
  Result<rig::SkinWeights> w = BoneHeatWeights(two, WeightedChain());
  ASSERT_TRUE(w.ok());
  ExpectValidWeights(*w, static_cast<int>(two.vertices.rows()));
  EXPECT_NEAR(WeightOf(*w, static_cast<int>(2 * n), 1), 1.0, 1e-12);  // the loose vertex
}

TEST(BoneHeatWeights, PruningTreatsMirrorImageBonesAlike) {
  // The tube's axis bone, and two bones just outside it at y = ±0.25, mirror images in y = 0.
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 2.0),
                                  testing::MakeBone(0, Vec3(0.5, 0.25, 0), 1.0),
                                  testing::MakeBone(0, Vec3(0.5, -0.25, 0), 1.0)};
  for (int b = 0; b < 3; ++b) bones[static_cast<size_t>(b)].weight_column = b;
  const rig::Skeleton skeleton = std::move(rig::Skeleton::Create(bones, "s").value());
  const rig::Mesh tube = Tube();
  // Two slots for three bones: on y = 0 the side bones tie and are cut together.
  Result<rig::SkinWeights> w = BoneHeatWeights(tube, skeleton, 2);
  ASSERT_TRUE(w.ok());
  ExpectValidWeights(*w, tube.vertex_count());
  int tied = 0;
  for (int r = 0; r < 41; ++r) {
    for (int a = 0; a < 16; ++a) {
      const int v = r * 16 + a, mirror = r * 16 + (8 - a + 16) % 16;  // angle π − angle
      EXPECT_NEAR(WeightOf(*w, v, 1), WeightOf(*w, mirror, 2), 1e-9) << "vertex " << v;
      if (a == 4 || a == 12) tied += WeightOf(*w, v, 1) == 0 && WeightOf(*w, v, 2) == 0 ? 1 : 0;
    }
  }
  EXPECT_GT(tied, 10);  // the midline vertices between the side bones kept only the axis bone
}

TEST(BoneHeatWeights, NoWeightedBoneIsAnError) {
  std::vector<rig::Bone> bones = {testing::MakeBone(-1, Vec3::Zero(), 1.0)};
  const rig::Skeleton s = std::move(rig::Skeleton::Create(bones, "s").value());
  EXPECT_FALSE(BoneHeatWeights(Tube(), s).ok());
}

TEST(BoneHeatWeights, TwoThreadsGiveTheWeightsOfOne) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/beast.json");
  const io::RigFile beast =
      io::ReadSeedRig(testing::SharedDataPath("seed-rigs/beast.json")).value();
  const int threads = ThreadCount();
  SetThreadCount(1);
  const rig::SkinWeights one = BoneHeatWeights(beast.rig.mesh, beast.rig.skeleton).value();
  SetThreadCount(2);
  const rig::SkinWeights two = BoneHeatWeights(beast.rig.mesh, beast.rig.skeleton).value();
  SetThreadCount(threads);
  EXPECT_EQ(one.offsets(), two.offsets());
  EXPECT_EQ(one.all_bones(), two.all_bones());
  EXPECT_EQ(one.all_weights(), two.all_weights());  // bit for bit
  EXPECT_GT(one.all_weights().size(), 0U);
}

TEST(BoneHeatWeights, TheSeedBeastGetsValidWeights) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/beast.json");
  const io::RigFile beast =
      io::ReadSeedRig(testing::SharedDataPath("seed-rigs/beast.json")).value();
  Result<rig::SkinWeights> w = BoneHeatWeights(beast.rig.mesh, beast.rig.skeleton);
  ASSERT_TRUE(w.ok()) << w.error().message;
  ExpectValidWeights(*w, beast.rig.mesh.vertex_count());
  // Skinning at rest (every T_i the identity) gives the rest mesh.
  const AffineList identity(static_cast<size_t>(beast.rig.skeleton.size()), Affine::Identity());
  MatX3d positions, normals;
  LinearBlendSkinning(beast.rig.mesh.vertices, beast.rig.mesh.normals, *w, identity, &positions,
                      &normals);
  EXPECT_LE((positions - beast.rig.mesh.vertices).cwiseAbs().maxCoeff(), 1e-12);
  // Each weighted bone's weight peaks near its own segment: at the vertex where bone b weighs
  // most, b's segment is at most twice as far as the nearest segment (buried bones such as the
  // beast's bone 9, inside the hips, peak low but still next to their own segment).
  const rig::Skeleton& s = beast.rig.skeleton;
  auto distance = [&](const Vec3& p, int b) {
    const Vec3 a = s.bone(b).rest_T.translation(),
               t = s.bone(b).rest_T * Vec3(s.bone(b).length, 0, 0);
    const double u =
        std::clamp((p - a).dot(t - a) / std::max((t - a).squaredNorm(), 1e-300), 0.0, 1.0);
    return (p - (a + u * (t - a))).norm();
  };
  for (int b = 0; b < s.size(); ++b) {
    if (s.bone(b).weight_column < 0) continue;
    int peak = 0;
    for (int v = 0; v < w->vertex_count(); ++v) {
      if (WeightOf(*w, v, b) > WeightOf(*w, peak, b)) peak = v;
    }
    const Vec3 p = beast.rig.mesh.vertices.row(peak);
    double nearest = std::numeric_limits<double>::infinity();
    for (int o = 0; o < s.size(); ++o) {
      if (s.bone(o).weight_column >= 0) nearest = std::min(nearest, distance(p, o));
    }
    EXPECT_GT(WeightOf(*w, peak, b), 0.1) << "bone " << b;
    EXPECT_LE(distance(p, b), 2 * nearest + 1e-9) << "bone " << b;
  }
}

}  // namespace
}  // namespace marionette::skinning
