#include "core/gltf/rig_gltf_scene.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

#include "core/animation/handle_edits.h"
#include "core/animation/sample_track.h"
#include "core/base/parallel_for.h"
#include "core/character/default_character.h"
#include "core/frame/evaluate_frame.h"
#include "core/gltf/gltf_evaluation.h"
#include "core/gltf/gltf_rig.h"
#include "core/io/bvh_rig.h"
#include "core/io/fbx_scene.h"
#include "core/io/gltf_reader.h"
#include "core/io/gltf_writer.h"
#include "core/io/seed_rig_reader.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/skinning/linear_blend_skinning.h"
#include "tests/support/gltf_scenes.h"
#include "tests/support/rig_builders.h"
#include "tests/support/test_data.h"

namespace marionette::gltf {
namespace {

// A 2-bone chain along +x (bone 1 from (1,0,0) to (2,0,0)), with one linear key at 1 s bending
// bone 1 by 90° about its canonical z: R(0, 90, 0) = Rz(90°).
rig::Rig ChainRig() { return testing::MakeChainRig(2, 1.0); }

TEST(RigGltfScene, BoneNodesAreTheCanonicalFramesAndKeysAreBakedPerFrame) {
  animation::Clip clip;
  clip.tracks.push_back(
      {1, {{0.0, Vec3::Zero(), animation::Interpolation::kLinear}, {1.0, Vec3(0, 90, 0)}}});
  const io::GltfScene scene = RigGltfScene(ChainRig(), clip, {2.0, -1, 2});
  ASSERT_EQ(scene.nodes.size(), 2u);  // no mesh: no mesh node, but the skin of the bones
  ASSERT_EQ(scene.skins.size(), 1u);
  EXPECT_EQ(scene.skins[0].joints, (std::vector<int>{0, 1}));
  EXPECT_EQ(scene.skins[0].skeleton, 0);
  // inverseBindMatrix = rest_T⁻¹: bone 1's tail is at (1, 0, 0).
  EXPECT_EQ(scene.skins[0].inverse_bind_matrices[1].col(3), Eigen::Vector4d(-1, 0, 0, 1));
  EXPECT_EQ(scene.nodes[1].parent, 0);
  EXPECT_EQ(scene.nodes[0].children, std::vector<int>{1});
  EXPECT_EQ(scene.scene_roots, std::vector<int>{0});
  EXPECT_EQ(scene.nodes[1].translation, Vec3(1, 0, 0));  // rest_T(0)⁻¹ · rest_T(1)
  ASSERT_EQ(scene.animations.size(), 1u);
  const io::GltfChannel& channel = scene.animations[0].channels.at(0);
  EXPECT_EQ(channel.node, 1);
  EXPECT_EQ(channel.interpolation, io::GltfInterpolation::kLinear);
  EXPECT_EQ(channel.times, (std::vector<double>{0, 0.5, 1.0}));  // frames 0..2 at 2 fps (not −1)
  // Frame 2 (1 s): a quarter turn about z is (0, 0, sin 45°, cos 45°).
  const double h = std::sqrt(0.5);
  EXPECT_NEAR((channel.values.row(2) - Eigen::RowVector4d(0, 0, h, h)).norm(), 0, 1e-15);
  // Frame 1 (0.5 s): the linear key is halfway, 45°.
  const double s = std::sin(std::numbers::pi / 8), c = std::cos(std::numbers::pi / 8);
  EXPECT_NEAR((channel.values.row(1) - Eigen::RowVector4d(0, 0, s, c)).norm(), 0, 1e-15);
}

TEST(RigGltfScene, TwoThreadsBakeTheAnimationOfOne) {
  // 40 keyed bones (5 chunks of bones) over 241 frames (4 chunks of frames).
  const rig::Rig rig = testing::MakeChainRig(40, 0.1);
  animation::Clip clip;
  for (int b = 0; b < 40; ++b) {
    clip.tracks.push_back(
        {b, {{0.0, Vec3(b, 0, 0)}, {3.0, Vec3(0, 2.0 * b, -b)}, {10.0, Vec3(5, 0, 1)}}});
  }
  const int threads = ThreadCount();
  SetThreadCount(1);
  const io::GltfScene one = RigGltfScene(rig, clip, {24.0, 0, 240});
  SetThreadCount(2);
  const io::GltfScene two = RigGltfScene(rig, clip, {24.0, 0, 240});
  SetThreadCount(threads);
  ASSERT_EQ(one.animations.size(), 1u);
  ASSERT_EQ(two.animations.size(), 1u);
  const std::vector<io::GltfChannel>& a = one.animations[0].channels;
  const std::vector<io::GltfChannel>& b = two.animations[0].channels;
  ASSERT_EQ(a.size(), 40u);
  ASSERT_EQ(b.size(), 40u);
  for (size_t c = 0; c < a.size(); ++c) {
    EXPECT_EQ(a[c].node, b[c].node);
    EXPECT_EQ(a[c].node, static_cast<int>(c));  // in the clip's order
    EXPECT_EQ(a[c].times, b[c].times);
    EXPECT_EQ(a[c].values, b[c].values) << "channel " << c;  // bit for bit
  }
}

struct Reimport {
  double diagonal = 0;
  double worst_joint = 0;  // |global(joint) − T_i · rest_T_i| (translation + diagonal × linear)
  double worst_vertex = 0;  // skinned positions
};

// Exports rig + clip (as `file`), reads it back with the glTF reader, and compares the glTF
// evaluation at every frame of the range with Marionette's forward kinematics and skinning.
Reimport ExportAndCompare(const rig::Rig& rig, const animation::Clip& clip,
                          const animation::TimeRange& range, const std::string& file) {
  const std::string path = testing::MakeTempDir("export") + "/" + file;
  EXPECT_TRUE(io::WriteGltf(RigGltfScene(rig, clip, range), path).ok());
  const Result<io::GltfScene> read = io::ReadGltf(path);
  EXPECT_TRUE(read.ok()) << read.error().message;
  Reimport out;
  if (!read.ok()) return out;
  const Eigen::AlignedBox3d box =
      rig.has_mesh() ? Eigen::AlignedBox3d(rig.mesh.vertices.colwise().minCoeff().transpose(),
                                           rig.mesh.vertices.colwise().maxCoeff().transpose())
                     : Eigen::AlignedBox3d();
  out.diagonal = rig.has_mesh() ? box.diagonal().norm() : rig.skeleton.RestSize();
  for (int f = std::max(0, range.start_frame); f <= range.end_frame; ++f) {
    const double t = f / range.fps;
    const frame::Frame frame = frame::EvaluateFrame(rig, clip, t, {.skin = rig.has_mesh()});
    const AffineList& transforms = frame.transforms;
    const AffineList globals = GlobalTransforms(*read, LocalTransforms(*read, 0, t));
    for (int i = 0; i < rig.skeleton.size(); ++i) {
      const rig::Bone& bone = rig.skeleton.bone(i);
      const Affine expected = transforms[static_cast<size_t>(i)] * bone.rest_T * bone.scale_axes;
      const Affine& got = globals[static_cast<size_t>(i)];
      out.worst_joint =
          std::max(out.worst_joint, (got.translation() - expected.translation()).norm() +
                                        out.diagonal * (got.linear() - expected.linear()).norm());
    }
    if (!rig.has_mesh()) continue;
    const MatX3d& skinned = frame.positions[0];
    const MatX3d positions =
        PrimitivePositions(*read, static_cast<int>(read->nodes.size()) - 1, 0, globals);
    out.worst_vertex =
        std::max(out.worst_vertex, (positions - skinned).rowwise().norm().maxCoeff());
  }
  std::printf(
      "%s: diagonal %.4g, worst joint %.3g (%.3g x diag), worst vertex %.3g (%.3g x diag)\n",
      file.c_str(), out.diagonal, out.worst_joint, out.worst_joint / out.diagonal, out.worst_vertex,
      out.worst_vertex / out.diagonal);
  return out;
}

TEST(RigGltfScene, TheDefaultCharactersWaveComesBackAtEveryFrame) {
  // The 4 cm grid: the same generator and weights as the 2 cm character, 4× faster to build.
  Result<character::DefaultCharacter> character = character::MakeDefaultCharacter(0.04);
  ASSERT_TRUE(character.ok()) << character.error().message;
  for (const char* file : {"wave.glb", "wave.gltf"}) {
    const Reimport r = ExportAndCompare(character->rig, character->clip, {24.0, 0, 72}, file);
    EXPECT_LE(r.worst_joint, 1e-4 * r.diagonal) << file;
    EXPECT_LE(r.worst_vertex, 1e-4 * r.diagonal) << file;
    EXPECT_GT(r.diagonal, 1.0);
  }
}

TEST(RigGltfScene, TheRobotArmsClipComesBackAtEveryFrame) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<io::RigFile> arm = io::ReadSeedRig(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(arm.ok()) << arm.error().message;
  ASSERT_FALSE(arm->clip.tracks.empty());
  const Reimport r = ExportAndCompare(arm->rig, arm->clip, {24.0, 0, 144}, "arm.glb");
  EXPECT_LE(r.worst_joint, 1e-4 * r.diagonal);
  EXPECT_LE(r.worst_vertex, 1e-4 * r.diagonal);
}

// Export bakes Bézier keys like the others: the arm's clip made Bézier, every key's out-handle
// on θ1 dragged to a free, flat handle (an ease), still comes back at every frame.
TEST(RigGltfScene, BezierKeysAreBakedLikeTheOthers) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  Result<io::RigFile> arm = io::ReadSeedRig(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  ASSERT_TRUE(arm.ok()) << arm.error().message;
  animation::Clip clip = arm->clip;
  for (animation::Track& track : clip.tracks) {
    for (size_t k = 0; k < track.keys.size(); ++k) {
      animation::ConvertInterpolation(track.keys, k, animation::Interpolation::kBezier);
      animation::ChannelHandles& handles = track.keys[k].handles[0];
      handles.out_type = animation::HandleType::kFree;
      handles.out = {0.4, 0.0};
    }
  }
  ASSERT_NE(animation::SampleTrack(clip.tracks[0], 0.3),
            animation::SampleTrack(arm->clip.tracks[0], 0.3));
  const Reimport r = ExportAndCompare(arm->rig, clip, {24.0, 0, 144}, "arm-bezier.glb");
  EXPECT_LE(r.worst_joint, 1e-4 * r.diagonal);
  EXPECT_LE(r.worst_vertex, 1e-4 * r.diagonal);
}

// An imported glTF character (quaternion tracks, cubic splines and root translation included)
// goes back out and comes back at every frame.
TEST(RigGltfScene, AGltfCharactersQuaternionTracksComeBackAtEveryFrame) {
  for (const char* file :
       {"gltf/RiggedFigure/RiggedFigure.glb", "gltf/SkinSamplerTest/SkinSamplerTest.gltf"}) {
    MARIONETTE_REQUIRE_SHARED_DATA(file);
    Result<io::RigFile> rig = ReadGltfRig(testing::SharedDataPath(file));
    ASSERT_TRUE(rig.ok()) << rig.error().message;
    ASSERT_TRUE(rig->clip.tracks.at(0).quaternion);
    const int end = static_cast<int>(std::ceil(rig->clip.EndTime() * 24));
    const Reimport r = ExportAndCompare(rig->rig, rig->clip, {24.0, 0, end}, "figure.glb");
    EXPECT_LE(r.worst_joint, 1e-4 * r.diagonal) << file;
    EXPECT_LE(r.worst_vertex, 1e-4 * r.diagonal) << file;
  }
}

TEST(RigGltfScene, BvhMotionWithRootTranslationComesBackAtEveryFrame) {
  const std::string path = std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/valid.bvh";
  Result<io::RigFile> bvh = io::ReadBvhRig(path);
  ASSERT_TRUE(bvh.ok()) << bvh.error().message;
  const Reimport r = ExportAndCompare(bvh->rig, bvh->clip, *bvh->range, "valid.glb");
  EXPECT_LE(r.worst_joint, 1e-4 * r.diagonal);
}

// The skinned positions of skin 0's meshes in `scene` at t (animation `animation`), by the
// specification's evaluation, in node order then primitive order (#V by 3).
MatX3d SpecificationPositions(const io::GltfScene& scene, int animation, double t) {
  const AffineList globals = GlobalTransforms(scene, LocalTransforms(scene, animation, t));
  MatX3d out(0, 3);
  for (int n = 0; n < static_cast<int>(scene.nodes.size()); ++n) {
    const io::GltfNode& node = scene.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0 || node.skin != 0) continue;
    for (size_t p = 0; p < scene.meshes[static_cast<size_t>(node.mesh)].primitives.size(); ++p) {
      const MatX3d part = PrimitivePositions(scene, n, static_cast<int>(p), globals);
      out.conservativeResize(out.rows() + part.rows(), 3);
      out.bottomRows(part.rows()) = part;
    }
  }
  return out;
}

// Opened and exported again, a textured character keeps its texture coordinates (as floats), its
// materials and its texture's bytes exactly; a mesh of two materials comes back as two primitives,
// vertex for vertex.
TEST(RigGltfScene, TexturesMaterialsAndTextureCoordinatesComeBack) {
  const std::string fox_path = "gltf/Fox/Fox.glb";
  MARIONETTE_REQUIRE_SHARED_DATA(fox_path);
  const Result<io::RigFile> fox = ReadGltfRig(testing::SharedDataPath(fox_path));
  ASSERT_TRUE(fox.ok()) << fox.error().message;
  const std::string path = testing::MakeTempDir("textures") + "/fox.glb";
  ASSERT_TRUE(io::WriteGltf(RigGltfScene(fox->rig, fox->clip, {24.0, 0, 24}), path).ok());
  const Result<io::RigFile> back = ReadGltfRig(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->rig.mesh.uvs, fox->rig.mesh.uvs);
  ASSERT_EQ(back->rig.textures.size(), 1u);
  EXPECT_EQ(back->rig.textures[0]->encoded, fox->rig.textures[0]->encoded);
  EXPECT_EQ(back->rig.textures[0]->image.pixels, fox->rig.textures[0]->image.pixels);
  ASSERT_EQ(back->rig.materials.size(), 1u);
  EXPECT_EQ(back->rig.materials[0].name, "fox_material");
  EXPECT_EQ(back->rig.mesh.triangle_materials, fox->rig.mesh.triangle_materials);

  // Two materials: the quad cut into its two triangles, each a primitive of its own three
  // vertices, the second on a plain red material.
  io::GltfScene two = testing::TexturedQuadScene();
  const io::GltfPrimitive whole = two.meshes[0].primitives[0];
  two.meshes[0].primitives.clear();
  for (const std::vector<int>& corners : {std::vector<int>{0, 2, 3}, std::vector<int>{0, 1, 2}}) {
    io::GltfPrimitive half;
    half.positions = whole.positions(corners, Eigen::all);
    half.normals = whole.normals(corners, Eigen::all);
    half.uvs = whole.uvs(corners, Eigen::all);
    half.joints = whole.joints(corners, Eigen::all);
    half.weights = whole.weights(corners, Eigen::all);
    half.triangles.resize(1, 3);
    half.triangles << 0, 1, 2;
    half.material = static_cast<int>(two.meshes[0].primitives.size());
    two.meshes[0].primitives.push_back(half);
  }
  io::GltfMaterial red;
  red.name = "red";
  red.base_color << 1, 0, 0, 1;
  two.materials.push_back(red);
  const Result<io::RigFile> quad = GltfRig(two, 0, -1, "two.glb");
  ASSERT_TRUE(quad.ok()) << quad.error().message;
  EXPECT_EQ(quad->rig.mesh.triangle_materials, (std::vector<int>{0, 1}));
  const io::GltfScene exported = RigGltfScene(quad->rig, quad->clip, {24.0, 0, 0});
  ASSERT_EQ(exported.meshes[0].primitives.size(), 2u);
  for (int p = 0; p < 2; ++p) {
    const io::GltfPrimitive& want = two.meshes[0].primitives[static_cast<size_t>(p)];
    const io::GltfPrimitive& got = exported.meshes[0].primitives[static_cast<size_t>(p)];
    EXPECT_EQ(got.material, p);
    EXPECT_EQ(got.positions, want.positions);
    EXPECT_EQ(got.uvs, want.uvs);
    EXPECT_EQ(got.triangles, want.triangles);
  }
  ASSERT_EQ(exported.materials.size(), 2u);
  EXPECT_EQ(exported.materials[1].base_color, red.base_color);
  EXPECT_EQ(exported.materials[0].base_color_image, 0);
  EXPECT_EQ(exported.images[0].bytes, two.images[0].bytes);
}

// A translation track glTF cannot hold as it is (Catmull-Rom keys before time 0) and a root moved
// by an older file's root translation are baked adaptively too: within the tolerance at 1,000
// random times, every bone's head and tip.
TEST(RigGltfScene, TranslationsGltfCannotHoldAreBakedWithinTheTolerance) {
  const rig::Rig rig = ChainRig();
  animation::Clip clip;
  clip.tracks.push_back({1,
                         {{0.0, Vec3::Zero(), animation::Interpolation::kCatmullRom},
                          {0.7, Vec3(10, 60, -20), animation::Interpolation::kCatmullRom},
                          {2.0, Vec3(0, 90, 0), animation::Interpolation::kCatmullRom}}});
  animation::VectorTrack move;
  move.bone = 1;
  for (const auto& [t, v] : {std::pair{-0.5, Vec3(0, 0, 0)}, std::pair{0.3, Vec3(0.2, 0.1, 0)},
                             std::pair{1.1, Vec3(-0.1, 0.3, 0.2)}, std::pair{2.0, Vec3(0, 0, 0)}}) {
    move.keys.push_back({t, v, animation::Interpolation::kCatmullRom});
  }
  clip.translations.push_back(move);
  clip.root_translation = {{0.0, Vec3::Zero()}, {0.35, Vec3(0.1, 0, 0)}, {1.9, Vec3(0.4, 0.2, 0)}};
  const double tolerance = 1e-4;
  const io::GltfScene scene = RigGltfScene(rig, clip, {24.0, 0, 48}, BakeOptions{tolerance});
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> time(0, 2);
  std::vector<double> times;
  for (int i = 0; i < 1000; ++i) times.push_back(time(rng));
  const double worst = ExportedBoneError(rig, clip, scene, 0, times);
  EXPECT_LE(worst, tolerance);
  std::printf("worst %.3g at 1000 random times (tolerance %g)\n", worst, tolerance);
  // And at a key every frame the root translation's keys off the frames already stray.
  const io::GltfScene frames = RigGltfScene(rig, clip, {24.0, 0, 48});
  EXPECT_GT(ExportedBoneError(rig, clip, frames, 0, times), tolerance);
}

// A textured material on a mesh without texture coordinates is written without its texture
// (glTF binds a texture only with TEXCOORD_0); its colour stays.
TEST(RigGltfScene, ATextureWithoutTextureCoordinatesIsLeftOut) {
  io::GltfScene quad = testing::TexturedQuadScene();
  quad.meshes[0].primitives[0].uvs.resize(0, 2);
  quad.materials[0].base_color << 0.5, 0.25, 1, 1;
  const Result<io::RigFile> rig = GltfRig(quad, 0, -1, "quad.glb");
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  const io::GltfScene exported = RigGltfScene(rig->rig, rig->clip, {24.0, 0, 0});
  ASSERT_EQ(exported.materials.size(), 1u);
  EXPECT_EQ(exported.materials[0].base_color_image, -1);
  EXPECT_EQ(exported.materials[0].base_color, quad.materials[0].base_color);
  EXPECT_TRUE(exported.images.empty());
  EXPECT_EQ(exported.meshes[0].primitives[0].material, 0);
}

// Clip `a` of `source` as GltfRig made it (`rig`), exported over its keys at 24 fps to `path` and
// read back, against `source`, both evaluated by the specification at `times`.
struct RoundTrip {
  double worst = 0;   // the largest distance of a skinned vertex
  double extent = 0;  // the rest mesh's bounding-box diagonal
  int channels = 0;   // the export's
};
void RoundTripWorst(const io::GltfScene& source, int a, const io::RigFile& rig,
                    const std::string& path, const std::vector<double>& times, RoundTrip* out) {
  const animation::TimeRange range{24.0, 0, static_cast<int>(std::ceil(rig.clip.EndTime() * 24))};
  ASSERT_TRUE(io::WriteGltf(RigGltfScene(rig.rig, rig.clip, range), path).ok());
  const Result<io::GltfScene> exported = io::ReadGltf(path);
  ASSERT_TRUE(exported.ok()) << exported.error().message;
  ASSERT_EQ(exported->animations.size(), 1u) << path << " clip " << a;
  const MatX3d& rest = rig.rig.mesh.vertices;
  out->extent = (rest.colwise().maxCoeff() - rest.colwise().minCoeff()).norm();
  out->channels = static_cast<int>(exported->animations[0].channels.size());
  for (double t : times) {
    const MatX3d want = SpecificationPositions(source, a, t);
    const MatX3d got = SpecificationPositions(*exported, 0, t);
    ASSERT_EQ(got.rows(), want.rows()) << path;
    out->worst = std::max(out->worst, (got - want).rowwise().norm().maxCoeff());
  }
}

// 10 times drawn from `time`.
std::vector<double> RandomTimes(std::uniform_real_distribution<double>* time, std::mt19937* rng) {
  std::vector<double> times;
  for (int k = 0; k < 10; ++k) times.push_back((*time)(*rng));
  return times;
}

// Every shared glTF sample with a skin, clip by clip: imported into the rig model, exported
// (written and read back: float32) and evaluated by the specification at 10 random times within
// and beyond the clip's keys, against the specification's evaluation of the original file.
// docs/CLI.md quotes the worst (2.5e-7 × extent), so the bound is twice that.
TEST(RigGltfScene, EverySharedSampleComesBackAsTheSpecificationEvaluatesIt) {
  const std::vector<std::string> files = {"gltf/Fox/Fox.glb",
                                          "gltf/RecursiveSkeletons/RecursiveSkeletons.glb",
                                          "gltf/RiggedFigure/RiggedFigure.glb",
                                          "gltf/RiggedSimple/RiggedSimple-current.glb",
                                          "gltf/RiggedSimple/RiggedSimple.gltf",
                                          "gltf/SimpleSkin/SimpleSkin.gltf",
                                          "gltf/SkinSamplerTest/SkinSamplerTest.gltf"};
  std::mt19937 rng(17);
  const std::string dir = testing::MakeTempDir("round-trip");
  for (const std::string& file : files) {
    MARIONETTE_REQUIRE_SHARED_DATA(file);
    const Result<io::GltfScene> source = io::ReadGltf(testing::SharedDataPath(file));
    ASSERT_TRUE(source.ok()) << source.error().message;
    for (int a = 0; a < static_cast<int>(source->animations.size()); ++a) {
      const Result<io::RigFile> rig = GltfRig(*source, 0, a, file);
      ASSERT_TRUE(rig.ok()) << rig.error().message;
      const double end = rig->clip.EndTime();
      std::uniform_real_distribution<double> time(-0.1 * end, 1.1 * end);
      RoundTrip trip;
      RoundTripWorst(*source, a, *rig, dir + "/clip.glb", RandomTimes(&time, &rng), &trip);
      if (HasFatalFailure()) return;
      const double worst = trip.worst, extent = trip.extent;
      std::printf("%s clip %d \"%s\": %d channels, worst %.3g (%.3g x extent %.4g)\n", file.c_str(),
                  a, rig->clip.name.c_str(), trip.channels, worst, worst / extent, extent);
      EXPECT_LE(worst, 5e-7 * extent) << file << " clip " << a;  // the issue asked 1e-6
    }
  }
}

// FBX characters, clip by clip: imported (assimp, units and axes converted), exported as .glb and
// evaluated by the specification at 10 random times, against the FBX's own evaluation (its
// scene's, io::ReadFbxScene) at the same times.
TEST(RigGltfScene, FbxCharactersComeBackAsTheirFilesEvaluateThem) {
  const std::vector<std::string> files = {"fbx/ufbx/maya_game_sausage_7500_ascii_wiggle.fbx",
                                          "fbx/assimp/huesitos.fbx",
                                          "fbx/assimp/animation_with_skeleton.fbx"};
  std::mt19937 rng(23);
  const std::string dir = testing::MakeTempDir("fbx-round-trip");
  for (const std::string& file : files) {
    MARIONETTE_REQUIRE_SHARED_DATA(file);
    std::vector<std::string> warnings;
    const Result<io::GltfScene> source = io::ReadFbxScene(testing::SharedDataPath(file), &warnings);
    ASSERT_TRUE(source.ok()) << source.error().message;
    for (int a = 0; a < static_cast<int>(source->animations.size()); ++a) {
      const Result<io::RigFile> rig = GltfRig(*source, 0, a, file);
      ASSERT_TRUE(rig.ok()) << rig.error().message;
      std::uniform_real_distribution<double> time(0, rig->clip.EndTime());
      RoundTrip trip;
      RoundTripWorst(*source, a, *rig, dir + "/c.glb", RandomTimes(&time, &rng), &trip);
      if (HasFatalFailure()) return;
      const double worst = trip.worst, extent = trip.extent;
      std::printf("%s clip %d: worst %.3g (%.3g x extent %.4g)\n", file.c_str(), a, worst,
                  worst / extent, extent);
      EXPECT_LE(worst, 1e-4 * extent) << file;  // the bound
      EXPECT_LE(worst, 4e-7 * extent) << file;  // twice the 2e-7 docs/CLI.md quotes
    }
  }
}

}  // namespace
}  // namespace marionette::gltf
