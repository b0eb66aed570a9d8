#include "core/skinning/dual_quaternion_skinning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>
#include <vector>

#include "core/skinning/dual_quaternion.h"
#include "core/skinning/linear_blend_skinning.h"
#include "tests/support/rig_builders.h"

namespace marionette::skinning {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The 180° twist about x, written out exactly: diag(1, −1, −1).
Affine HalfTurnAboutX() {
  Affine t = Affine::Identity();
  t.linear().diagonal() << 1, -1, -1;
  return t;
}

Vec3 Row(const MatX3d& m, Eigen::Index v) { return m.row(v).transpose(); }

struct Skinned {
  MatX3d positions, normals;
  int fallbacks = 0;
};

Skinned Dqs(const MatX3d& rest, const MatX3d& rest_normals, const rig::SkinWeights& weights,
            const AffineList& t) {
  Skinned out;
  out.fallbacks =
      DualQuaternionSkinning(rest, rest_normals, weights, t, &out.positions, &out.normals);
  return out;
}

Skinned Lbs(const MatX3d& rest, const MatX3d& rest_normals, const rig::SkinWeights& weights,
            const AffineList& t) {
  Skinned out;
  LinearBlendSkinning(rest, rest_normals, weights, t, &out.positions, &out.normals);
  return out;
}

// Weights exactly as written, negative ones and any row sum included (FromSparse renormalises
// rows and keeps only positive weights): FromDense over #columns bones, bone b reading column b.
// dense: #V by #bones.
rig::SkinWeights DenseWeights(const Eigen::MatrixXd& dense) {
  std::vector<rig::Bone> bones;
  for (int b = 0; b < dense.cols(); ++b) {
    bones.push_back(testing::MakeBone(b - 1, Vec3(b, 0, 0), 1.0));
    bones.back().weight_column = b;
  }
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(bones), "test");
  EXPECT_TRUE(skeleton.ok());
  Result<rig::SkinWeights> weights = rig::SkinWeights::FromDense(dense, *skeleton, "test");
  EXPECT_TRUE(weights.ok());
  return std::move(weights).value();
}

double StoredWeightSum(const rig::SkinWeights& weights, int v) {
  double sum = 0;
  for (double w : weights.weights(v)) sum += w;
  return sum;
}

TEST(DualQuaternionSkinning, OneBoneWithWeightOneIsItsTransform) {
  // Bone 1 = Rz(90°) then translation (1, 2, 3): (1,0,0) -> (0,1,0) + (1,2,3) = (1,3,3), and the
  // normal (1,0,0) -> (0,1,0). The other vertices are checked against T v and R n.
  const AffineList t = {testing::RigidTransform(Vec3(1, 1, 0), 50, Vec3(5, 5, 5)),
                        testing::RigidTransform(Vec3::UnitZ(), 90, Vec3(1, 2, 3)),
                        testing::RotationAbout(Vec3(1, 2, 3), 70, Vec3(0.5, -1, 2))};
  MatX3d rest(3, 3), normals(3, 3);
  rest << 1, 0, 0, 0.3, -0.7, 2.1, -1.5, 0.25, 0.8;
  normals << 1, 0, 0, 0, 0.6, 0.8, -0.48, 0.6, 0.64;
  const rig::SkinWeights weights = rig::SkinWeights::FromSparse(3, 1, {1, 1, 2}, {1, 1, 1});
  const Skinned out = Dqs(rest, normals, weights, t);
  EXPECT_EQ(out.fallbacks, 0);
  EXPECT_NEAR((Row(out.positions, 0) - Vec3(1, 3, 3)).norm(), 0, 1e-15);
  EXPECT_NEAR((Row(out.normals, 0) - Vec3(0, 1, 0)).norm(), 0, 1e-15);
  double worst = 0;
  for (int v = 0; v < 3; ++v) {
    const Affine& bone = t[static_cast<size_t>(weights.bones(v)[0])];
    worst = std::max(worst, (Row(out.positions, v) - bone * Row(rest, v)).norm());
    worst = std::max(worst, (Row(out.normals, v) - bone.linear() * Row(normals, v)).norm());
  }
  std::printf("one bone, weight 1: worst |DQS - T v| (positions and normals) = %.2g\n", worst);
  EXPECT_LE(worst, 1e-12);
}

// A tube along x from 0 to 2: `rings` rings of `segments` vertices, radius 0.1, normals
// pointing outward; ring i at x = 2 i / (rings − 1).
struct Tube {
  int rings = 21;
  int segments = 32;
  double radius = 0.1;
  MatX3d positions, normals;
};

Tube MakeTube() {
  Tube tube;
  tube.positions.resize(static_cast<Eigen::Index>(tube.rings) * tube.segments, 3);
  tube.normals.resize(tube.positions.rows(), 3);
  for (int i = 0; i < tube.rings; ++i) {
    const double x = 2.0 * i / (tube.rings - 1);
    for (int s = 0; s < tube.segments; ++s) {
      const double phi = 2 * kPi * s / tube.segments;
      const int v = i * tube.segments + s;
      tube.positions.row(v) << x, tube.radius * std::cos(phi), tube.radius * std::sin(phi);
      tube.normals.row(v) << 0, std::cos(phi), std::sin(phi);
    }
  }
  return tube;
}

// Bone 0 weight 1 − s and bone 1 weight s, s = smoothstep of x over [0.6, 1.4] (½ at x = 1).
rig::SkinWeights TubeWeights(const Tube& tube) {
  std::vector<int32_t> bones;
  std::vector<double> weights;
  for (Eigen::Index v = 0; v < tube.positions.rows(); ++v) {
    const double u = std::clamp((tube.positions(v, 0) - 0.6) / 0.8, 0.0, 1.0);
    const double s = u * u * (3 - 2 * u);
    bones.insert(bones.end(), {0, 1});
    weights.insert(weights.end(), {1 - s, s});
  }
  return rig::SkinWeights::FromSparse(static_cast<int>(tube.positions.rows()), 2, bones, weights);
}

// Area of the polygon of ring i: ½ |Σ p_k × p_k+1| (any plane).
double RingArea(const Tube& tube, const MatX3d& positions, int ring) {
  Vec3 twice_area = Vec3::Zero();
  for (int s = 0; s < tube.segments; ++s) {
    const int a = ring * tube.segments + s;
    const int b = ring * tube.segments + (s + 1) % tube.segments;
    twice_area += Row(positions, a).cross(Row(positions, b));
  }
  return 0.5 * twice_area.norm();
}

TEST(DualQuaternionSkinning, TwistedTubeKeepsItsMiddleSection) {
  // Bone 1 twisted 180° about x about its start (1, 0, 0): T_1 = rest_T Rx(180°) rest_T⁻¹. At
  // x = 1 the weights are ½, ½. LBS blends the matrices: ½ (I + diag(1,−1,−1)) = diag(1, 0, 0),
  // the ring collapses to a point ("candy wrapper"). DQS blends q_0 = 1 and q_1 = i (r·r = 0,
  // no flip) into (1 + i)/√2 = Rx(90°): the ring turns a quarter and keeps its area, and
  // (1, 0.1, 0) goes to (1, 0, 0.1).
  const rig::Skeleton chain = testing::MakeChain(2, 1.0);
  const Affine& rest_t = chain.bone(1).rest_T;
  const AffineList t = {Affine::Identity(), rest_t * HalfTurnAboutX() * rest_t.inverse()};
  const Tube tube = MakeTube();
  const rig::SkinWeights weights = TubeWeights(tube);
  const Skinned dqs = Dqs(tube.positions, tube.normals, weights, t);
  const Skinned lbs = Lbs(tube.positions, tube.normals, weights, t);
  EXPECT_EQ(dqs.fallbacks, 0);
  const int middle = tube.rings / 2;
  const double rest_area = RingArea(tube, tube.positions, middle);
  const double dqs_percent = 100 * RingArea(tube, dqs.positions, middle) / rest_area;
  const double lbs_percent = 100 * RingArea(tube, lbs.positions, middle) / rest_area;
  std::printf("tube twisted 180 deg: middle section area DQS %.4f%%, LBS %.4f%% of rest (%.6f)\n",
              dqs_percent, lbs_percent, rest_area);
  EXPECT_GE(dqs_percent, 95);
  EXPECT_LT(lbs_percent, 10);
  const int first_of_middle = middle * tube.segments;  // (1, 0.1, 0), normal (0, 1, 0)
  EXPECT_NEAR((Row(dqs.positions, first_of_middle) - Vec3(1, 0, 0.1)).norm(), 0, 1e-15);
  EXPECT_NEAR((Row(dqs.normals, first_of_middle) - Vec3(0, 0, 1)).norm(), 0, 1e-15);
  double smallest = 100;
  for (int ring = 0; ring < tube.rings; ++ring) {
    smallest = std::min(
        smallest, 100 * RingArea(tube, dqs.positions, ring) / RingArea(tube, tube.positions, ring));
  }
  std::printf("tube twisted 180 deg: smallest section area with DQS %.10f%%\n", smallest);
  EXPECT_NEAR(smallest, 100, 1e-9);
}

// Axis (cos φ, −sin φ, 0). At 180° about it, Eigen's matrix-to-quaternion conversion takes its
// largest diagonal entry positive: x > 0 for φ < 45°, y > 0 for φ > 45°, so half turns about
// φ = 45° ∓ δ come out as (0, a(45° − δ)) and −(0, a(45° + δ)): opposite hemispheres.
Vec3 Axis(double phi_degrees) {
  const double phi = phi_degrees * kPi / 180;
  return Vec3(std::cos(phi), -std::sin(phi), 0);
}

TEST(DualQuaternionSkinning, AntipodalPairBlendsToTheirRotation) {
  // 50/50 blend of half turns about a(45° − δ) and a(45° + δ) through pivot c. Flipped into one
  // hemisphere, the real parts sum to (0, 2 cos δ a(45°)), so the vertex gets the half turn about
  // a(45°) through c: v -> c + R (v − c). Without the flip the sum would be 2 sin δ long (a
  // collapse for small δ). Each vertex is listed with both influence orders.
  const Vec3 pivot(0.5, 1, -0.25);
  MatX3d rest(2, 3), normals(2, 3);
  rest << 1.2, -0.4, 0.9, 1.2, -0.4, 0.9;
  normals << 0, 0.6, 0.8, 0, 0.6, 0.8;
  const rig::SkinWeights weights =
      rig::SkinWeights::FromSparse(2, 2, {0, 1, 1, 0}, {0.5, 0.5, 0.5, 0.5});
  const Affine expected = testing::RotationAbout(Axis(45), 180, pivot);
  for (double delta : {1e-7, 10.0}) {
    const AffineList t = {testing::RotationAbout(Axis(45 - delta), 180, pivot),
                          testing::RotationAbout(Axis(45 + delta), 180, pivot)};
    const DualQuaternion q0 = DualQuaternion::FromRigid(t[0]);
    const DualQuaternion q1 = DualQuaternion::FromRigid(t[1]);
    ASSERT_LT(q0.RealDot(q1), 0) << "the pair must come out antipodal";
    DualQuaternion unflipped = DualQuaternion::Zero();
    unflipped.AddScaled(0.5, q0);
    unflipped.AddScaled(0.5, q1);
    const Skinned out = Dqs(rest, normals, weights, t);
    EXPECT_EQ(out.fallbacks, 0);
    double worst = 0;
    for (int v = 0; v < 2; ++v) {
      worst = std::max(worst, (Row(out.positions, v) - expected * Row(rest, v)).norm());
      worst = std::max(worst, (Row(out.normals, v) - expected.linear() * Row(normals, v)).norm());
    }
    std::printf(
        "antipodal pair, delta %g deg: r0.r1 = %.6f, unflipped |r| = %.3g, worst DQS error "
        "%.2g\n",
        delta, q0.RealDot(q1), unflipped.RealNorm(), worst);
    EXPECT_LE(worst, 1e-12);
  }
}

TEST(DualQuaternionSkinning, NonRigidBoneFallsBackToLbs) {
  // Bones 0 and 2: Rz(40°) and Rz(80°) about the origin; bone 1 scales x by 2 (not rigid).
  //   v0: bone 0 only          -> Rz(40°) v (DQS)
  //   v1: bones 0, 2 at ½, ½   -> Rz(60°) v (DQS: (cos 20°, sin 20° k) + (cos 40°, sin 40° k)
  //                               ∝ (cos 30°, sin 30° k); LBS would shrink it by cos 20°)
  //   v2: bones 0, 1 at .3, .7 -> LBS
  //   v3: bone 1 only          -> LBS = T_1 v
  //   v4: bone 2, and bone 1 with weight exactly 0 (unused) -> Rz(80°) v (DQS)
  const AffineList t = {
      testing::RigidTransform(Vec3::UnitZ(), 40, Vec3::Zero()),
      testing::RigidTransform(Vec3::UnitZ(), 30, Vec3(0.5, 0, 0)) * Eigen::Scaling(2.0, 1.0, 1.0),
      testing::RigidTransform(Vec3::UnitZ(), 80, Vec3::Zero())};
  MatX3d rest(5, 3), normals(5, 3);
  for (int v = 0; v < 5; ++v) {
    rest.row(v) << 1 + 0.1 * v, 0.2, -0.3 * v;
    normals.row(v) = Eigen::RowVector3d(0.6, 0.8, 0.1 * v).normalized();
  }
  const rig::SkinWeights weights = rig::SkinWeights::FromSparse(
      5, 2, {0, 0, 0, 2, 0, 1, 1, 1, 2, 1}, {1, 0, 0.5, 0.5, 0.3, 0.7, 1, 0, 1, 0});
  const Skinned dqs = Dqs(rest, normals, weights, t);
  const Skinned lbs = Lbs(rest, normals, weights, t);
  std::printf("non-rigid bone: %d of 5 vertices fell back to LBS\n", dqs.fallbacks);
  EXPECT_EQ(dqs.fallbacks, 2);
  const Affine rz60 = testing::RigidTransform(Vec3::UnitZ(), 60, Vec3::Zero());
  const Affine expected_dqs[] = {t[0], rz60, Affine::Identity(), Affine::Identity(), t[2]};
  for (int v : {0, 1, 4}) {
    const Affine& e = expected_dqs[v];
    EXPECT_NEAR((Row(dqs.positions, v) - e * Row(rest, v)).norm(), 0, 1e-12) << "vertex " << v;
    EXPECT_NEAR((Row(dqs.normals, v) - e.linear() * Row(normals, v)).norm(), 0, 1e-12);
  }
  std::printf("non-rigid bone: at v1 |LBS - DQS| = %.4f (LBS shrinks by cos 20 deg)\n",
              (dqs.positions.row(1) - lbs.positions.row(1)).norm());
  for (int v : {2, 3}) {
    EXPECT_NEAR((dqs.positions.row(v) - lbs.positions.row(v)).norm(), 0, 1e-12) << "vertex " << v;
    EXPECT_NEAR((dqs.normals.row(v) - lbs.normals.row(v)).norm(), 0, 1e-12) << "vertex " << v;
  }
  EXPECT_NEAR((Row(dqs.positions, 3) - t[1] * Row(rest, 3)).norm(), 0, 1e-15);
}

TEST(DualQuaternionSkinning, CancellingBlendFallsBackToLbs) {
  // Real parts 1 (identity), i (half turn about x) and (1 + i)/√2 (quarter turn about x) with
  // weights 1, 1, −√2: they sum to ~0, no rotation to normalise, so the vertex is skinned by
  // LBS: Σ w T v = (1,1,0) + (1,−1,0) − √2 (1,0,1) = (2 − √2, 0, −√2).
  Affine quarter = Affine::Identity();
  quarter.linear() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const AffineList t = {Affine::Identity(), HalfTurnAboutX(), quarter};
  MatX3d rest(1, 3), normals(1, 3);
  rest << 1, 1, 0;
  normals << 0, 1, 0;
  const rig::SkinWeights weights = DenseWeights(Eigen::RowVector3d(1, 1, -std::sqrt(2.0)));
  const Skinned dqs = Dqs(rest, normals, weights, t);
  const Skinned lbs = Lbs(rest, normals, weights, t);
  std::printf("cancelling blend: %d fallback, position (%.6f, %.6f, %.6f)\n", dqs.fallbacks,
              dqs.positions(0, 0), dqs.positions(0, 1), dqs.positions(0, 2));
  EXPECT_EQ(dqs.fallbacks, 1);
  EXPECT_NEAR((Row(dqs.positions, 0) - Vec3(2 - std::sqrt(2.0), 0, -std::sqrt(2.0))).norm(), 0,
              1e-15);
  EXPECT_NEAR((dqs.positions.row(0) - lbs.positions.row(0)).norm(), 0, 1e-15);
  EXPECT_NEAR((dqs.normals.row(0) - lbs.normals.row(0)).norm(), 0, 1e-15);
}

// `count` vertices with random positions, unit normals and `slots` positive weights over
// `bones` bones; vertex 2k + 1 has the weights of vertex 2k.
struct RandomSkin {
  MatX3d positions, normals;
  rig::SkinWeights weights;
};

RandomSkin MakeRandomSkin(int count, int slots, int bones, std::mt19937* rng) {
  std::uniform_real_distribution<double> coordinate(-1, 2), unit(0, 1);
  std::uniform_int_distribution<int> bone(0, bones - 1);
  RandomSkin skin;
  skin.positions.resize(count, 3);
  skin.normals.resize(count, 3);
  std::vector<int32_t> ids;
  std::vector<double> w;
  for (int v = 0; v < count; ++v) {
    skin.positions.row(v) << coordinate(*rng), coordinate(*rng), coordinate(*rng);
    skin.normals.row(v) = Eigen::RowVector3d(unit(*rng) - 0.5, unit(*rng) - 0.5, 0.3).normalized();
    for (int k = 0; k < slots; ++k) {
      const bool repeat = v % 2 == 1;
      const size_t previous = ids.size() - static_cast<size_t>(slots);
      ids.push_back(repeat ? ids[previous] : bone(*rng));
      w.push_back(repeat ? w[previous] : unit(*rng) + 0.01);
    }
  }
  skin.weights = rig::SkinWeights::FromSparse(count, slots, ids, w);
  return skin;
}

AffineList RandomRigid(int bones, std::mt19937* rng) {
  std::uniform_real_distribution<double> unit(-1, 1), angle(-180, 180);
  AffineList t;
  for (int i = 0; i < bones; ++i) {
    t.push_back(testing::RigidTransform(Vec3(unit(*rng), unit(*rng), unit(*rng)), angle(*rng),
                                        Vec3(unit(*rng), unit(*rng), unit(*rng))));
  }
  return t;
}

TEST(DualQuaternionSkinning, RestPoseGivesRestMesh) {
  std::mt19937 rng(5);
  const RandomSkin skin = MakeRandomSkin(200, 4, 5, &rng);
  const Skinned rest =
      Dqs(skin.positions, skin.normals, skin.weights, AffineList(5, Affine::Identity()));
  EXPECT_EQ(rest.fallbacks, 0);
  EXPECT_EQ(rest.positions, skin.positions);
  const double normal_error = (rest.normals - skin.normals).cwiseAbs().maxCoeff();
  std::printf("rest pose: max |normal - rest normal| = %.2g\n", normal_error);
  EXPECT_LE(normal_error, 1e-15);
}

TEST(DualQuaternionSkinning, EqualWeightsMoveVerticesRigidlyWithUnitNormals) {
  // Vertices 2k and 2k + 1 share their weights, so one rigid transform moves both.
  std::mt19937 rng(9);
  const RandomSkin skin = MakeRandomSkin(400, 3, 5, &rng);
  const Skinned out = Dqs(skin.positions, skin.normals, skin.weights, RandomRigid(5, &rng));
  EXPECT_EQ(out.fallbacks, 0);
  double worst_distance = 0, worst_normal = 0;
  for (int v = 0; v < 400; v += 2) {
    const double rest_distance = (skin.positions.row(v) - skin.positions.row(v + 1)).norm();
    const double distance = (out.positions.row(v) - out.positions.row(v + 1)).norm();
    worst_distance = std::max(worst_distance, std::abs(distance - rest_distance));
    worst_normal = std::max(worst_normal, std::abs(out.normals.row(v).norm() - 1));
  }
  std::printf("random rigid bones: worst distance change %.2g, worst |n| - 1 %.2g\n",
              worst_distance, worst_normal);
  EXPECT_LE(worst_distance, 1e-13);
  EXPECT_LE(worst_normal, 1e-15);
}

TEST(DualQuaternionSkinning, OnlyWeightRatiosMatterNegativeWeightsIncluded) {
  // All three bones share one rigid T: every blend is (Σ w) q, which normalises to ±q, the same
  // transform, so DQS gives T v for any row with Σ w ≠ 0. LBS gives (Σ w) T v instead (the
  // affine blend keeps the weight sum), equal only where the stored row sums to 1.
  const Affine one = testing::RotationAbout(Vec3(0.2, -1, 0.7), 123, Vec3(0.3, 0.1, -2));
  const AffineList t(3, one);
  const int count = 5;
  MatX3d rest(count, 3), normals(count, 3);
  for (int v = 0; v < count; ++v) {
    rest.row(v) << 0.5 * v, 1 - v, 0.25;
    normals.row(v) = Eigen::RowVector3d(1, 0.5 * v, -0.2).normalized();
  }
  Eigen::MatrixXd dense(count, 3);
  dense << 0.7, -0.2, 0.9,  // sum 1.4
      -0.3, -0.5, 0,        // sum −0.8
      -3, 0, 2,             // sum −1
      1.5, 0, 0,            // sum 1.5
      0, 0, -1;             // sum −1
  const rig::SkinWeights weights = DenseWeights(dense);
  const Skinned dqs = Dqs(rest, normals, weights, t);
  const Skinned lbs = Lbs(rest, normals, weights, t);
  EXPECT_EQ(dqs.fallbacks, 0);
  for (int v = 0; v < count; ++v) {
    const Vec3 expected = one * Row(rest, v);
    const double sum = StoredWeightSum(weights, v);
    std::printf(
        "weights ratio test, vertex %d: stored sum %+.4f, |DQS - T v| %.2g, |LBS - T v| "
        "%.4f\n",
        v, sum, (Row(dqs.positions, v) - expected).norm(),
        (Row(lbs.positions, v) - expected).norm());
    EXPECT_NEAR((Row(dqs.positions, v) - expected).norm(), 0, 1e-12) << "vertex " << v;
    EXPECT_NEAR((Row(dqs.normals, v) - one.linear() * Row(normals, v)).norm(), 0, 1e-12);
    EXPECT_NEAR((Row(lbs.positions, v) - sum * expected).norm(), 0, 1e-12) << "vertex " << v;
  }
}

TEST(DualQuaternionSkinning, VertexWithoutInfluenceStaysAtRest) {
  // Vertex 0 has no nonzero weight; vertex 1's only entry is a zero weight on a scaled bone.
  const AffineList t = {testing::RigidTransform(Vec3(1, 2, 3), 60, Vec3(1, 1, 1)),
                        Affine(Eigen::Scaling(3.0, 1.0, 1.0))};
  MatX3d rest(2, 3), normals(2, 3);
  rest << 0.3, 0.2, 0.1, -1, 2, 0.5;
  normals << 0, 0, 1, 0.6, 0, 0.8;
  const rig::SkinWeights weights = rig::SkinWeights::FromSparse(2, 1, {0, 1}, {0.0, 0.0});
  const Skinned out = Dqs(rest, normals, weights, t);
  EXPECT_EQ(out.fallbacks, 0);
  EXPECT_EQ(out.positions, rest);
  EXPECT_EQ(out.normals, normals);
}

TEST(DualQuaternionSkinning, WithoutWeightsTheMeshStaysAtRest) {
  MatX3d rest(2, 3), normals(2, 3);
  rest << 0.3, 0.2, 0.1, 1.5, 0, 0;
  normals << 0, 0, 1, 0, 1, 0;
  const Skinned out = Dqs(rest, normals, rig::SkinWeights(),
                          {testing::RigidTransform(Vec3::UnitX(), 10, Vec3::Zero())});
  EXPECT_EQ(out.fallbacks, 0);
  EXPECT_EQ(out.positions, rest);
  EXPECT_EQ(out.normals, normals);
}

TEST(DualQuaternionSkinning, WithoutRestNormalsWritesNoNormals) {
  MatX3d rest(1, 3), out, out_normals;
  rest << 1, 0, 0;
  const rig::SkinWeights weights = rig::SkinWeights::FromSparse(1, 1, {0}, {1});
  EXPECT_EQ(DualQuaternionSkinning(rest, MatX3d(), weights,
                                   {testing::RigidTransform(Vec3::UnitZ(), 90, Vec3(1, 2, 3))},
                                   &out, &out_normals),
            0);
  EXPECT_NEAR((Row(out, 0) - Vec3(1, 3, 3)).norm(), 0, 1e-15);
  EXPECT_EQ(out_normals.rows(), 0);
}

}  // namespace
}  // namespace marionette::skinning
