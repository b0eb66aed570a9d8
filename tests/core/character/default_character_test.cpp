#include "core/character/default_character.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "core/animation/sample_track.h"
#include "core/edit/pose_mirror.h"
#include "core/geometry/closed_surface_facing.h"
#include "core/geometry/mesh_topology.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/pose.h"
#include "core/kinematics/transformed_tips.h"
#include "core/skinning/linear_blend_skinning.h"
#include "tests/support/float_contract.h"

namespace marionette::character {
namespace {

const DefaultCharacter& Character() {
  static const DefaultCharacter character = [] {
    auto made = MakeDefaultCharacter();
    EXPECT_TRUE(made.ok()) << (made.ok() ? "" : made.error().message);
    return std::move(made).value();
  }();
  return character;
}
const rig::Rig& Rig() { return Character().rig; }
int BoneIndex(const std::string& name) { return Rig().skeleton.FindBone(name); }

// Posed vertices (#V by 3) for per-bone xzx angles.
MatX3d Skin(const std::vector<Vec3>& xzx) {
  AffineList transforms;
  kinematics::ForwardKinematics(Rig().skeleton, kinematics::PoseFromEulerAngles(xzx), &transforms);
  MatX3d positions, normals;
  skinning::LinearBlendSkinning(Rig().mesh.vertices, Rig().mesh.normals, Rig().weights, transforms,
                                &positions, &normals);
  return positions;
}

TEST(DefaultCharacter, SkinIsOneClosedManifoldSphere) {
  const rig::Mesh& mesh = Rig().mesh;
  EXPECT_GE(mesh.vertex_count(), 10000);
  // The counts docs/DEFAULT_CHARACTER.md gives; the generator is deterministic, so any change to
  // the body, the grid or the mesher shows here (and the document needs updating with it).
  EXPECT_EQ(mesh.vertex_count(), 21832);
  EXPECT_EQ(mesh.triangle_count(), 43660);
  const geometry::MeshTopology topology =
      geometry::AnalyzeMeshTopology(mesh.triangles, mesh.vertex_count());
  EXPECT_TRUE(topology.IsClosedOrientedManifold());
  EXPECT_EQ(topology.boundary_edges, 0);
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.vertex_count, mesh.vertex_count());  // no unused vertex
  EXPECT_EQ(topology.components, 1);
  EXPECT_EQ(topology.EulerCharacteristic(), 2);  // genus 0: no handle, no hole
  // Wound counter-clockwise seen from outside, so the viewport culls its back faces.
  EXPECT_EQ(geometry::ClosedSurfaceFacing(mesh.vertices, mesh.triangles),
            geometry::SurfaceFacing::kCounterClockwise);
}

TEST(DefaultCharacter, PositionsNormalsAndWeightsAreFiniteAndNormalsPointOut) {
  const rig::Mesh& mesh = Rig().mesh;
  EXPECT_TRUE(mesh.vertices.allFinite());
  EXPECT_TRUE(mesh.normals.allFinite());
  for (double w : Rig().weights.all_weights()) EXPECT_TRUE(std::isfinite(w));
  const MatX3d face_normals = rig::ComputeVertexNormals(mesh.vertices, mesh.triangles);
  int agreeing = 0;
  for (int v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NEAR(mesh.normals.row(v).norm(), 1.0, 1e-12);
    agreeing += mesh.normals.row(v).dot(face_normals.row(v)) > 0.5 ? 1 : 0;
  }
  // The field's normals and the triangles' (counter-clockwise outside) agree almost everywhere.
  EXPECT_GT(agreeing, 0.99 * mesh.vertex_count());
}

TEST(DefaultCharacter, WeightsArePartitionsOfUnityWithAtMostEightInfluences) {
  const rig::SkinWeights& weights = Rig().weights;
  ASSERT_EQ(weights.vertex_count(), Rig().mesh.vertex_count());
  EXPECT_LE(weights.max_influences(), 8);
  for (int v = 0; v < weights.vertex_count(); ++v) {
    double sum = 0;
    for (double w : weights.weights(v)) {
      EXPECT_GE(w, 0.0);
      EXPECT_LE(w, 1.0);
      sum += w;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "vertex " << v;
  }
}

TEST(DefaultCharacter, EveryBoneLeadsTheSkinAroundIt) {
  std::map<int, int> led;
  for (int v = 0; v < Rig().weights.vertex_count(); ++v) ++led[Rig().weights.HeaviestBone(v)];
  for (int b = 0; b < Rig().skeleton.size(); ++b) {
    EXPECT_GT(led[b], 10) << Rig().skeleton.bone(b).name;
  }
  // The top of the head belongs to the head, the sole of the left foot to the foot.
  int top = 0, toe = 0;
  for (int v = 0; v < Rig().mesh.vertex_count(); ++v) {
    if (Rig().mesh.vertices(v, 1) > Rig().mesh.vertices(top, 1)) top = v;
    if (Rig().mesh.vertices(v, 2) > Rig().mesh.vertices(toe, 2)) toe = v;
  }
  EXPECT_EQ(Rig().weights.HeaviestBone(top), BoneIndex("head"));
  const std::string toe_bone = Rig().skeleton.bone(Rig().weights.HeaviestBone(toe)).name;
  EXPECT_TRUE(toe_bone == "toe.L" || toe_bone == "toe.R") << toe_bone;
}

TEST(DefaultCharacter, RestPoseGivesTheRestMesh) {
  const MatX3d posed = Skin(std::vector<Vec3>(Rig().skeleton.size(), Vec3::Zero()));
  EXPECT_LE((posed - Rig().mesh.vertices).cwiseAbs().maxCoeff(), 1e-12);
}

// Index of each vertex's mirror image (x → −x), found by position to `tolerance` metres.
std::vector<int> MirrorVertices(const MatX3d& vertices, double tolerance) {
  std::map<std::tuple<long, long, long>, int> cells;
  auto cell = [&](double x, double y, double z) {
    return std::make_tuple(std::lround(x / tolerance), std::lround(y / tolerance),
                           std::lround(z / tolerance));
  };
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    cells[cell(vertices(v, 0), vertices(v, 1), vertices(v, 2))] = static_cast<int>(v);
  }
  std::vector<int> mirror;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    auto it = cells.find(cell(-vertices(v, 0), vertices(v, 1), vertices(v, 2)));
    mirror.push_back(it == cells.end() ? -1 : it->second);
  }
  return mirror;
}

TEST(DefaultCharacter, MirroredBonesGetMirroredWeights) {
  const std::vector<int> mirror = MirrorVertices(Rig().mesh.vertices, 1e-9);
  const Eigen::MatrixXd dense = Rig().weights.ToDense(Rig().skeleton);
  std::vector<int> mirror_bone;
  for (const rig::Bone& bone : Rig().skeleton.bones()) {
    const std::string other = edit::MirroredBoneName(bone.name);
    mirror_bone.push_back(other.empty() ? Rig().skeleton.FindBone(bone.name)
                                        : Rig().skeleton.FindBone(other));
  }
  int unmatched = 0;
  double worst = 0;
  for (int v = 0; v < Rig().mesh.vertex_count(); ++v) {
    if (mirror[v] < 0) {
      ++unmatched;
      continue;
    }
    for (int b = 0; b < Rig().skeleton.size(); ++b) {
      worst = std::max(worst, std::abs(dense(v, b) - dense(mirror[v], mirror_bone[b])));
    }
  }
  EXPECT_EQ(unmatched, 0);
  EXPECT_LE(worst, 1e-10);  // measured 3.4e-12
  std::printf("largest |w_b(v) - w_mirror(b)(mirror(v))| = %.3g\n", worst);
}

TEST(DefaultCharacter, BendingTheLeftElbowMovesOnlyTheLeftForearmAndHand) {
  std::vector<Vec3> xzx(Rig().skeleton.size(), Vec3::Zero());
  xzx[BoneIndex("forearm.L")] = Vec3(0, 90, 0);
  const MatX3d posed = Skin(xzx);
  std::set<std::string> still = {"hips", "spine.001", "spine.002", "spine.003", "neck", "head"};
  for (const char* part : {"clavicle.R", "upper_arm.R", "forearm.R", "hand.R", "thumb.01.R",
                           "thumb.02.R", "finger.01.R", "finger.02.R", "finger.03.R"}) {
    still.insert(part);
  }
  double hand_min = 1e9, still_max = 0;
  int hand_vertices = 0;
  for (int v = 0; v < Rig().mesh.vertex_count(); ++v) {
    const std::string bone = Rig().skeleton.bone(Rig().weights.HeaviestBone(v)).name;
    const double moved = (posed.row(v) - Rig().mesh.vertices.row(v)).norm();
    const bool left_hand =
        bone.ends_with(".L") &&
        (bone.starts_with("hand.") || bone.starts_with("finger.") || bone.starts_with("thumb."));
    if (left_hand) {
      hand_min = std::min(hand_min, moved);
      ++hand_vertices;
    }
    if (still.count(bone)) still_max = std::max(still_max, moved);
  }
  // The hand turns rigidly with the forearm about the elbow's axis, from which its vertices are
  // 0.26 m to 0.45 m away; a 90° turn moves a point at distance r by r√2, so every hand vertex
  // moves 0.368 m or more (measured 0.3683 m).
  EXPECT_GT(hand_vertices, 500);
  EXPECT_GT(hand_min, 0.36);
  // Torso, head and right arm: still to within rounding (heat weights are exactly 0 there after
  // pruning, or tiny; measured 9.6e-16 m).
  EXPECT_LT(still_max, 1e-14);
  std::printf("left hand moves >= %.4f m; torso, head, right arm move <= %.3g m\n", hand_min,
              still_max);
}

TEST(DefaultCharacter, WaveClipIsLongEnoughAndStaysInsideTheLimits) {
  const animation::Clip& clip = Character().clip;
  EXPECT_GE(clip.EndTime() - clip.StartTime(), 2.0);
  EXPECT_GE(clip.KeyCount(), 6);
  for (const animation::Track& track : clip.tracks) EXPECT_GE(track.keys.size(), 6u);
  std::vector<Vec3> xzx;
  for (double t = clip.StartTime(); t <= clip.EndTime() + 1e-9; t += 1.0 / 240) {
    animation::SampleClip(clip, t, Rig().skeleton.size(), &xzx);
    for (int b = 0; b < Rig().skeleton.size(); ++b) {
      const rig::Bone& bone = Rig().skeleton.bone(b);
      EXPECT_TRUE((xzx[b].array() >= bone.xzx_min.array() - 1e-9).all() &&
                  (xzx[b].array() <= bone.xzx_max.array() + 1e-9).all())
          << bone.name << " at t = " << t << ": " << xzx[b].transpose();
    }
  }
  animation::SampleClip(clip, clip.EndTime(), Rig().skeleton.size(), &xzx);
  for (const Vec3& angles : xzx) EXPECT_EQ(angles, Vec3::Zero());  // loops back to rest
}

TEST(DefaultCharacter, WaveRaisesTheRightHandAboveTheShoulder) {
  std::vector<Vec3> xzx;
  animation::SampleClip(Character().clip, 1.4, Rig().skeleton.size(), &xzx);
  AffineList transforms;
  kinematics::ForwardKinematics(Rig().skeleton, kinematics::PoseFromEulerAngles(xzx), &transforms);
  const std::vector<Vec3> tips = kinematics::TransformedTips(Rig().skeleton, transforms);
  const Vec3 hand = tips[BoneIndex("hand.R")], shoulder = tips[BoneIndex("clavicle.R")];
  EXPECT_GT(hand.y(), shoulder.y() + 0.2) << hand.transpose();
  EXPECT_LT(hand.x(), 0);  // still on the right side
}

TEST(DefaultCharacter, IkHandlesOnBothHandsAndFeet) {
  std::set<std::string> names;
  for (const rig::IkHandleSetup& handle : Character().handles) {
    names.insert(Rig().skeleton.bone(handle.bone).name);
    const bool foot = Rig().skeleton.bone(handle.bone).name.starts_with("foot");
    EXPECT_EQ(handle.pinned, foot);
  }
  EXPECT_EQ(names, (std::set<std::string>{"hand.L", "hand.R", "foot.L", "foot.R"}));
}

}  // namespace
}  // namespace marionette::character

namespace marionette::character {
namespace {

// The same generator on a 3 cm grid (fast enough for the sanitizer build): thin parts such as the
// thumbs come apart at this resolution, but every part is still a closed, oriented sphere and the
// weights keep their properties.
TEST(DefaultCharacterCoarse, EveryPartIsAClosedSphereWithValidSymmetricWeights) {
  Result<DefaultCharacter> coarse = MakeDefaultCharacter(0.03);
  ASSERT_TRUE(coarse.ok());
  const rig::Rig& rig = coarse->rig;
  const geometry::MeshTopology topology =
      geometry::AnalyzeMeshTopology(rig.mesh.triangles, rig.mesh.vertex_count());
  EXPECT_TRUE(topology.IsClosedOrientedManifold());
  EXPECT_EQ(topology.EulerCharacteristic(), 2 * topology.components);
  EXPECT_GT(rig.mesh.vertex_count(), 5000);
  for (int v = 0; v < rig.weights.vertex_count(); ++v) {
    double sum = 0;
    for (double w : rig.weights.weights(v)) sum += w;
    ASSERT_NEAR(sum, 1.0, 1e-12);
  }
  const std::vector<int> mirror = MirrorVertices(rig.mesh.vertices, 1e-9);
  const Eigen::MatrixXd dense = rig.weights.ToDense(rig.skeleton);
  double worst = 0;
  for (int v = 0; v < rig.mesh.vertex_count(); ++v) {
    ASSERT_GE(mirror[v], 0);
    for (int b = 0; b < rig.skeleton.size(); ++b) {
      const std::string other = edit::MirroredBoneName(rig.skeleton.bone(b).name);
      const int mb = other.empty() ? b : rig.skeleton.FindBone(other);
      worst = std::max(worst, std::abs(dense(v, b) - dense(mirror[v], mb)));
    }
  }
  EXPECT_LE(worst, 1e-11);  // measured 1.2e-13
  std::printf("3 cm grid: largest |w_b(v) - w_mirror(b)(mirror(v))| = %.3g\n", worst);
}

// The float skinning kernels on the default character (45k vertices, up to 8 influences), 5
// random poses: within the contract of the double kernels (docs/PERFORMANCE.md, "Float kernels").
TEST(DefaultCharacter, FloatSkinningIsWithinTheContractOfTheDoubleKernels) {
  const testing::FloatSkinningErrors e = testing::MeasureFloatSkinning(Rig(), 5, 3);
  std::printf(
      "default character: LBS %.3g / %.3g, DQS %.3g / %.3g (position per extent / normal)\n",
      e.lbs_position, e.lbs_normal, e.dqs_position, e.dqs_normal);
  EXPECT_LE(e.lbs_position, 1e-6);
  EXPECT_LE(e.lbs_normal, 1e-6);
  EXPECT_LE(e.dqs_position, 1e-6);
  EXPECT_LE(e.dqs_normal, 1e-6);
  EXPECT_EQ(e.dqs_fallbacks_f, e.dqs_fallbacks);
}

}  // namespace
}  // namespace marionette::character
