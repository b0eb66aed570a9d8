#include "core/io/gltf_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "core/io/read_file_bytes.h"
#include "tests/core/io/gltf_test_files.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

using testing::Bytes;
using testing::GltfBuilder;
using testing::WriteTestFile;

// glTF componentType values.
constexpr int kUnsignedByte = 5121;
constexpr int kShort = 5122;
constexpr int kUnsignedShort = 5123;
constexpr int kFloat = 5126;

Result<GltfScene> ReadShared(const std::string& relative) {
  return ReadGltf(testing::SharedDataPath("gltf/" + relative));
}

std::string CorpusPath(const std::string& name) {
  return std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/gltf/" + name;
}

// The angle between two rotations in radians, q and -q being the same rotation.
double RotationAngle(const Quat& a, const Quat& b) { return a.angularDistance(b); }

// Every field of two scenes is equal (exactly: both come from the same bytes).
void ExpectSameScene(const GltfScene& a, const GltfScene& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    SCOPED_TRACE("node " + std::to_string(i));
    const GltfNode& x = a.nodes[i];
    const GltfNode& y = b.nodes[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent);
    EXPECT_EQ(x.children, y.children);
    EXPECT_EQ(x.translation, y.translation);
    EXPECT_EQ(x.rotation.coeffs(), y.rotation.coeffs());
    EXPECT_EQ(x.scale, y.scale);
    EXPECT_EQ(x.has_matrix, y.has_matrix);
    EXPECT_EQ(x.matrix, y.matrix);
    EXPECT_EQ(x.mesh, y.mesh);
    EXPECT_EQ(x.skin, y.skin);
  }
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    EXPECT_EQ(a.meshes[m].name, b.meshes[m].name);
    ASSERT_EQ(a.meshes[m].primitives.size(), b.meshes[m].primitives.size());
    for (size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
      SCOPED_TRACE("mesh " + std::to_string(m) + " primitive " + std::to_string(p));
      const GltfPrimitive& x = a.meshes[m].primitives[p];
      const GltfPrimitive& y = b.meshes[m].primitives[p];
      EXPECT_EQ(x.positions, y.positions);
      EXPECT_EQ(x.normals, y.normals);
      EXPECT_EQ(x.uvs, y.uvs);
      EXPECT_EQ(x.triangles, y.triangles);
      EXPECT_EQ(x.joints, y.joints);
      EXPECT_EQ(x.weights, y.weights);
    }
  }
  ASSERT_EQ(a.skins.size(), b.skins.size());
  for (size_t s = 0; s < a.skins.size(); ++s) {
    EXPECT_EQ(a.skins[s].name, b.skins[s].name);
    EXPECT_EQ(a.skins[s].joints, b.skins[s].joints);
    EXPECT_EQ(a.skins[s].inverse_bind_matrices, b.skins[s].inverse_bind_matrices);
    EXPECT_EQ(a.skins[s].skeleton, b.skins[s].skeleton);
  }
  ASSERT_EQ(a.animations.size(), b.animations.size());
  for (size_t i = 0; i < a.animations.size(); ++i) {
    EXPECT_EQ(a.animations[i].name, b.animations[i].name);
    ASSERT_EQ(a.animations[i].channels.size(), b.animations[i].channels.size());
    for (size_t c = 0; c < a.animations[i].channels.size(); ++c) {
      SCOPED_TRACE("animation " + std::to_string(i) + " channel " + std::to_string(c));
      const GltfChannel& x = a.animations[i].channels[c];
      const GltfChannel& y = b.animations[i].channels[c];
      EXPECT_EQ(x.node, y.node);
      EXPECT_EQ(x.path, y.path);
      EXPECT_EQ(x.interpolation, y.interpolation);
      EXPECT_EQ(x.times, y.times);
      EXPECT_EQ(x.values, y.values);
    }
  }
  EXPECT_EQ(a.scene_roots, b.scene_roots);
}

// ---- The shared Khronos samples (values read independently with Python's struct) ----

TEST(GltfReaderSamples, RiggedSimpleGltfWithExternalBin) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/RiggedSimple/RiggedSimple.gltf");
  const Result<GltfScene> scene = ReadShared("RiggedSimple/RiggedSimple.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->nodes.size(), 5u);
  EXPECT_EQ(scene->scene_roots, std::vector<int>{0});
  // Node 0's matrix is a rotation of -90 degrees about x: decomposed, not kept.
  const GltfNode& root = scene->nodes[0];
  EXPECT_FALSE(root.has_matrix);
  EXPECT_EQ(root.children, (std::vector<int>{4, 1}));
  EXPECT_LT(
      RotationAngle(root.rotation, Quat(Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitX()))),
      1e-12);
  EXPECT_EQ(root.translation, Vec3::Zero());
  EXPECT_NEAR((root.scale - Vec3::Ones()).norm(), 0, 1e-15);
  EXPECT_EQ(scene->nodes[1].mesh, 0);
  EXPECT_EQ(scene->nodes[1].skin, 0);
  EXPECT_EQ(scene->nodes[1].parent, 0);
  EXPECT_EQ(scene->nodes[2].parent, 4);
  EXPECT_EQ(scene->nodes[2].translation, Vec3(0.0, -3.156060017772689e-07, -4.1803297996521));
  EXPECT_NEAR(scene->nodes[2].rotation.norm(), 1.0, 1e-15);
  EXPECT_NEAR(scene->nodes[2].rotation.w() / scene->nodes[2].rotation.x(),
              -0.7094652056694031 / -0.7047404050827026, 1e-12);

  ASSERT_EQ(scene->meshes.size(), 1u);
  EXPECT_EQ(scene->meshes[0].name, "Cylinder");
  ASSERT_EQ(scene->meshes[0].primitives.size(), 1u);
  const GltfPrimitive& cylinder = scene->meshes[0].primitives[0];
  ASSERT_EQ(cylinder.positions.rows(), 96);
  ASSERT_EQ(cylinder.triangles.rows(), 188);
  EXPECT_EQ(cylinder.positions.row(0),
            Eigen::RowVector3d(0.0, -0.9999995827674866, -4.575077056884766));
  EXPECT_EQ(cylinder.positions.row(95),
            Eigen::RowVector3d(0.08780615776777267, -0.4414314925670624, 4.575077056884766));
  EXPECT_EQ(cylinder.normals.row(0),
            Eigen::RowVector3d(0.0, -0.7646421194076538, -0.6444553136825562));
  EXPECT_EQ(cylinder.uvs.rows(), 0);
  EXPECT_EQ(cylinder.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(cylinder.triangles.row(187), Eigen::RowVector3i(67, 61, 95));
  ASSERT_EQ(cylinder.joints.rows(), 96);
  ASSERT_EQ(cylinder.weights.rows(), 96);
  EXPECT_EQ(cylinder.joints.maxCoeff(), 1);
  EXPECT_EQ(cylinder.weights(0, 0), 1.0);
  EXPECT_EQ(cylinder.weights.rightCols(4).cwiseAbs().maxCoeff(), 0.0);  // no JOINTS_1

  ASSERT_EQ(scene->skins.size(), 1u);
  const GltfSkin& skin = scene->skins[0];
  EXPECT_EQ(skin.name, "Armature");
  EXPECT_EQ(skin.joints, (std::vector<int>{2, 3}));
  EXPECT_EQ(skin.skeleton, 2);
  ASSERT_EQ(skin.inverse_bind_matrices.size(), 2u);
  EXPECT_EQ(skin.inverse_bind_matrices[0](1, 3), 4.18023681640625);
  EXPECT_EQ(skin.inverse_bind_matrices[0](2, 1), -0.9999778270721436);
  EXPECT_EQ(skin.inverse_bind_matrices[0](3, 3), 1.0);

  ASSERT_EQ(scene->animations.size(), 1u);
  const std::vector<GltfChannel>& channels = scene->animations[0].channels;
  ASSERT_EQ(channels.size(), 6u);
  EXPECT_EQ(channels[0].node, 2);
  EXPECT_EQ(channels[0].path, GltfPath::kTranslation);
  EXPECT_EQ(channels[0].interpolation, GltfInterpolation::kLinear);
  ASSERT_EQ(channels[0].times.size(), 3u);
  EXPECT_EQ(channels[0].times[0], 0.04166661947965622);  // the clip starts at 1/24 s
  EXPECT_EQ(channels[0].times[2], 2.0833330154418945);
  EXPECT_EQ(channels[1].path, GltfPath::kRotation);
  ASSERT_EQ(channels[1].values.rows(), 3);
  ASSERT_EQ(channels[1].values.cols(), 4);
  EXPECT_EQ(channels[1].values.row(0),
            Eigen::RowVector4d(-0.7047404050827026, -0.0, -0.0, -0.7094652056694031));
  EXPECT_EQ(channels[5].node, 3);
  EXPECT_EQ(channels[5].path, GltfPath::kScale);
  EXPECT_EQ(channels[5].values.cols(), 3);
}

TEST(GltfReaderSamples, RiggedSimpleCurrentGlbIsALaterExport) {
  // Not the same asset as RiggedSimple.gltf: 160 vertices, another hierarchy, 50 keys.
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/RiggedSimple/RiggedSimple-current.glb");
  const Result<GltfScene> scene = ReadShared("RiggedSimple/RiggedSimple-current.glb");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->nodes.size(), 5u);
  EXPECT_EQ(scene->nodes[0].name, "Z_UP");
  EXPECT_EQ(scene->nodes[3].name, "Bone");
  // Bone's matrix is a pure translation: decomposed exactly.
  EXPECT_FALSE(scene->nodes[3].has_matrix);
  EXPECT_EQ(scene->nodes[3].translation, Vec3(0.0, -1.3597299641787686e-07, -4.1803297996521));
  EXPECT_EQ(scene->nodes[3].rotation.coeffs(), Quat::Identity().coeffs());
  // Armature's matrix is a rotation of -90 degrees about z as floats store it (cos = -4.4e-8):
  // still exactly TRS in double arithmetic.
  EXPECT_FALSE(scene->nodes[1].has_matrix);
  EXPECT_LT(RotationAngle(scene->nodes[1].rotation,
                          Quat(Eigen::AngleAxisd(-std::numbers::pi / 2, Vec3::UnitZ()))),
            1e-7);
  const GltfPrimitive& cylinder = scene->meshes[0].primitives[0];
  EXPECT_EQ(cylinder.positions.rows(), 160);
  EXPECT_EQ(cylinder.triangles.rows(), 188);
  EXPECT_EQ(cylinder.triangles.row(187), Eigen::RowVector3i(70, 64, 101));
  EXPECT_EQ(scene->skins[0].joints, (std::vector<int>{3, 4}));
  EXPECT_EQ(scene->skins[0].inverse_bind_matrices[0](2, 3), 4.1803297996521);
  ASSERT_EQ(scene->animations[0].channels.size(), 3u);
  EXPECT_EQ(scene->animations[0].channels[1].node, 4);
  EXPECT_EQ(scene->animations[0].channels[1].times.size(), 50u);
  EXPECT_EQ(scene->animations[0].channels[1].values.row(1),
            Eigen::RowVector4d(0.012327802367508411, 0.00028990054852329195,
                               -3.5741229567065602e-06, -0.9999240040779114));
}

TEST(GltfReaderSamples, RiggedFigureGlb) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/RiggedFigure/RiggedFigure.glb");
  const Result<GltfScene> scene = ReadShared("RiggedFigure/RiggedFigure.glb");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->nodes.size(), 22u);
  EXPECT_EQ(scene->nodes[1].name, "Proxy");
  EXPECT_EQ(scene->nodes[21].name, "Armature");
  EXPECT_EQ(scene->nodes[2].parent, 21);
  EXPECT_EQ(scene->nodes[12].children, (std::vector<int>{19, 16, 13}));
  EXPECT_EQ(scene->scene_roots, std::vector<int>{0});
  const GltfPrimitive& proxy = scene->meshes[0].primitives[0];
  EXPECT_EQ(proxy.positions.rows(), 370);
  EXPECT_EQ(proxy.triangles.rows(), 256);
  EXPECT_EQ(proxy.positions.row(0),
            Eigen::RowVector3d(-0.0916299819946289, 0.09162980318069458, 1.1260000467300415));
  ASSERT_EQ(proxy.joints.rows(), 370);
  EXPECT_EQ(proxy.joints.row(1).head(4), Eigen::RowVector4i(1, 2, 3, 6));
  EXPECT_EQ(proxy.weights.row(0).head(4),
            Eigen::RowVector4d(0.5135279893875122, 0.4864720106124878, 0, 0));
  EXPECT_EQ(proxy.joints.maxCoeff(), 18);
  const GltfSkin& skin = scene->skins[0];
  ASSERT_EQ(skin.joints.size(), 19u);
  EXPECT_EQ(skin.joints[3], 19);
  EXPECT_EQ(skin.skeleton, 2);
  EXPECT_EQ(skin.inverse_bind_matrices[0](0, 2), 0.005814193747937679);
  EXPECT_EQ(skin.inverse_bind_matrices[1](2, 3), 0.02479100041091442);
  ASSERT_EQ(scene->animations.size(), 1u);
  ASSERT_EQ(scene->animations[0].channels.size(), 57u);
  const GltfChannel& rotation = scene->animations[0].channels[1];
  EXPECT_EQ(rotation.node, 2);
  EXPECT_EQ(rotation.times, (std::vector<double>{0.0, 1.25}));
  EXPECT_EQ(rotation.values(0, 3), -0.9992762804031372);
}

TEST(GltfReaderSamples, SimpleSkinWithDataUris) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/SimpleSkin/SimpleSkin.gltf");
  const Result<GltfScene> scene = ReadShared("SimpleSkin/SimpleSkin.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->nodes.size(), 3u);
  EXPECT_EQ(scene->scene_roots, (std::vector<int>{0, 1}));
  EXPECT_EQ(scene->nodes[2].translation, Vec3(0, 1, 0));
  const GltfPrimitive& primitive = scene->meshes[0].primitives[0];
  EXPECT_EQ(primitive.positions.rows(), 10);
  EXPECT_EQ(primitive.triangles.rows(), 8);
  EXPECT_EQ(primitive.positions.row(9), Eigen::RowVector3d(0.5, 2.0, 0.0));
  EXPECT_EQ(primitive.triangles.row(0), Eigen::RowVector3i(0, 1, 3));
  EXPECT_EQ(primitive.normals.rows(), 0);
  // The JOINTS_0 and WEIGHTS_0 accessors share one interleaved bufferView (byteStride 16).
  EXPECT_EQ(primitive.joints.row(1).head(4), Eigen::RowVector4i(0, 0, 0, 0));
  EXPECT_EQ(primitive.joints.row(2).head(4), Eigen::RowVector4i(0, 1, 0, 0));
  EXPECT_EQ(primitive.joints.row(4).head(4), Eigen::RowVector4i(0, 1, 0, 0));
  EXPECT_EQ(primitive.weights.row(4).head(4), Eigen::RowVector4d(0.5, 0.5, 0, 0));
  EXPECT_EQ(scene->skins[0].joints, (std::vector<int>{1, 2}));
  EXPECT_EQ(scene->skins[0].skeleton, -1);
  EXPECT_EQ(scene->skins[0].inverse_bind_matrices[1](1, 3), -1.0);
  const GltfChannel& channel = scene->animations[0].channels[0];
  ASSERT_EQ(channel.times.size(), 12u);
  EXPECT_EQ(channel.times.back(), 5.5);
  // Rotation keys as stored: rounded to 3 digits, not unit length.
  EXPECT_EQ(channel.values.row(1), Eigen::RowVector4d(0, 0, 0.382999986410141, 0.9240000247955322));
}

TEST(GltfReaderSamples, SkinSamplerTestKeepsKeysAsStored) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/SkinSamplerTest/SkinSamplerTest.gltf");
  const Result<GltfScene> scene = ReadShared("SkinSamplerTest/SkinSamplerTest.gltf");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->nodes.size(), 5u);
  EXPECT_EQ(scene->nodes[1].name, "SkinnedRibbon");
  EXPECT_EQ(scene->nodes[1].translation, Vec3(5, 5, 5));
  EXPECT_EQ(scene->nodes[1].scale, Vec3(2, 2, 2));
  EXPECT_EQ(scene->meshes[0].primitives[0].positions.rows(), 14);
  EXPECT_EQ(scene->meshes[0].primitives[0].triangles.rows(), 12);
  EXPECT_EQ(scene->skins[0].joints, (std::vector<int>{2, 3, 4}));
  ASSERT_EQ(scene->animations.size(), 3u);
  EXPECT_EQ(scene->animations[0].name, "linear");
  EXPECT_EQ(scene->animations[1].name, "step");
  EXPECT_EQ(scene->animations[2].name, "cubic");
  const GltfChannel& linear = scene->animations[0].channels[0];
  EXPECT_EQ(linear.interpolation, GltfInterpolation::kLinear);
  EXPECT_EQ(linear.times, (std::vector<double>{0.5, 1.0, 1.5, 2.0}));
  // The key stored as -q keeps its signs.
  EXPECT_EQ(linear.values.row(3),
            Eigen::RowVector4d(-0.0, -0.0, -0.8191520571708679, 0.5735764503479004));
  EXPECT_TRUE(std::signbit(linear.values(3, 0)));
  EXPECT_EQ(scene->animations[1].channels[1].interpolation, GltfInterpolation::kStep);
  const GltfChannel& cubic = scene->animations[2].channels[0];
  EXPECT_EQ(cubic.interpolation, GltfInterpolation::kCubicSpline);
  ASSERT_EQ(cubic.values.rows(), 12);  // 4 keys × (in-tangent, value, out-tangent)
  EXPECT_EQ(cubic.values.row(2),
            Eigen::RowVector4d(0, 0, 1.2000000476837158, -0.10000000149011612));
  const GltfChannel& scale = scene->animations[2].channels[2];
  EXPECT_EQ(scale.path, GltfPath::kScale);
  EXPECT_EQ(scale.values.rows(), 6);
}

TEST(GltfReaderSamples, InterpolationTestGlbWithAnIgnoredTexture) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/InterpolationTest/InterpolationTest.glb");
  const Result<GltfScene> scene = ReadShared("InterpolationTest/InterpolationTest.glb");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->nodes.size(), 10u);
  EXPECT_EQ(scene->scene_roots.size(), 10u);
  EXPECT_TRUE(scene->skins.empty());
  ASSERT_EQ(scene->meshes.size(), 2u);
  const GltfPrimitive& cube = scene->meshes[0].primitives[0];
  EXPECT_EQ(cube.positions.rows(), 24);
  EXPECT_EQ(cube.triangles.rows(), 12);  // UNSIGNED_BYTE indices
  EXPECT_EQ(cube.triangles.row(11), Eigen::RowVector3i(20, 23, 21));
  EXPECT_EQ(cube.positions.row(0), Eigen::RowVector3d(-1, 1, 1));
  EXPECT_EQ(cube.positions.row(1), Eigen::RowVector3d(-1, -1, -1));  // interleaved, byteStride 24
  EXPECT_EQ(cube.normals.row(0), Eigen::RowVector3d(-1, 0, 0));
  EXPECT_EQ(cube.normals.row(4), Eigen::RowVector3d(0, 0, -1));
  EXPECT_EQ(cube.joints.rows(), 0);
  const GltfPrimitive& plane = scene->meshes[1].primitives[0];
  ASSERT_EQ(plane.uvs.rows(), 4);
  EXPECT_EQ(plane.uvs.row(0), Eigen::RowVector2d(0, 1));
  ASSERT_EQ(scene->animations.size(), 9u);
  EXPECT_EQ(scene->animations[2].name, "CubicSpline Scale");
  const GltfChannel& cubic = scene->animations[2].channels[0];
  EXPECT_EQ(cubic.node, 2);
  EXPECT_EQ(cubic.interpolation, GltfInterpolation::kCubicSpline);
  EXPECT_EQ(cubic.times, (std::vector<double>{0, 0.5, 1, 1.5, 2}));
  EXPECT_EQ(cubic.values.rows(), 15);
  EXPECT_EQ(scene->animations[0].channels[0].interpolation, GltfInterpolation::kStep);
  EXPECT_EQ(scene->animations[0].channels[0].values.row(1), Eigen::RowVector3d(0, 0, 0));
  EXPECT_EQ(scene->animations[3].channels[0].path, GltfPath::kRotation);
}

TEST(GltfReaderSamples, RecursiveSkeletonsGlb) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/RecursiveSkeletons/RecursiveSkeletons.glb");
  const Result<GltfScene> scene = ReadShared("RecursiveSkeletons/RecursiveSkeletons.glb");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->nodes.size(), 924u);
  ASSERT_EQ(scene->skins.size(), 84u);
  for (const GltfSkin& skin : scene->skins) {
    EXPECT_EQ(skin.joints.size(), 10u);
    EXPECT_EQ(skin.inverse_bind_matrices.size(), 10u);
    EXPECT_EQ(skin.skeleton, -1);
  }
  EXPECT_EQ(scene->skins[0].inverse_bind_matrices[1](1, 3), -10.0);
  EXPECT_EQ(scene->skins[1].inverse_bind_matrices[0](1, 3), 5.684341886080802e-14);
  int skinned = 0;
  for (const GltfNode& node : scene->nodes) skinned += node.skin >= 0 && node.mesh == 0;
  EXPECT_EQ(skinned, 84);
  // No "scene" property: scenes[0], 88 roots (the skinned mesh nodes among them).
  ASSERT_EQ(scene->scene_roots.size(), 88u);
  EXPECT_EQ(scene->scene_roots[1], 10);
  const GltfPrimitive& mesh = scene->meshes[0].primitives[0];
  EXPECT_EQ(mesh.positions.rows(), 40);
  EXPECT_EQ(mesh.triangles.rows(), 76);
  EXPECT_EQ(mesh.positions.row(39), Eigen::RowVector3d(-5, 90, 5));
  ASSERT_EQ(scene->animations.size(), 1u);
  EXPECT_EQ(scene->animations[0].name, "Track0");
  ASSERT_EQ(scene->animations[0].channels.size(), 840u);
  const GltfChannel& first = scene->animations[0].channels[0];
  EXPECT_EQ(first.interpolation, GltfInterpolation::kLinear);  // the default
  EXPECT_EQ(first.times, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(first.values.row(1), Eigen::RowVector4d(0.0998334214091301, 0, 0, 0.9950041770935059));
}

// RiggedSimple.gltf + RiggedSimple0.bin repacked by the test as .glb and as a .gltf with the
// buffer in a data URI: the three files give the same scene.
TEST(GltfReaderSamples, GltfGlbAndDataUriFormsGiveEqualScenes) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/RiggedSimple/RiggedSimple.gltf");
  const std::string gltf_path = testing::SharedDataPath("gltf/RiggedSimple/RiggedSimple.gltf");
  const Result<std::string> text = ReadFileBytes(gltf_path);
  const Result<std::string> bin =
      ReadFileBytes(testing::SharedDataPath("gltf/RiggedSimple/RiggedSimple0.bin"));
  ASSERT_TRUE(text.ok() && bin.ok());
  nlohmann::json json = nlohmann::json::parse(*text);
  const std::string dir = testing::MakeTempDir("gltf-forms");
  json["buffers"][0]["uri"] = "data:application/gltf-buffer;base64," + testing::Base64(*bin);
  const std::string embedded = WriteTestFile(dir, "embedded.gltf", json.dump());
  json["buffers"][0].erase("uri");
  const std::string glb = WriteTestFile(dir, "packed.glb", testing::MakeGlb(json.dump(), *bin));

  const Result<GltfScene> from_gltf = ReadGltf(gltf_path);
  const Result<GltfScene> from_data_uri = ReadGltf(embedded);
  const Result<GltfScene> from_glb = ReadGltf(glb);
  ASSERT_TRUE(from_gltf.ok()) << from_gltf.error().message;
  ASSERT_TRUE(from_data_uri.ok()) << from_data_uri.error().message;
  ASSERT_TRUE(from_glb.ok()) << from_glb.error().message;
  ExpectSameScene(*from_gltf, *from_glb);
  ExpectSameScene(*from_gltf, *from_data_uri);
}

// ---- The corpus's valid files (tests/data/gltf), of which every bad file is a variant ----

TEST(GltfReaderCorpus, ValidGltfAndGlbGiveTheSameScene) {
  const Result<GltfScene> gltf = ReadGltf(CorpusPath("valid.gltf"));
  const Result<GltfScene> glb = ReadGltf(CorpusPath("valid.glb"));
  ASSERT_TRUE(gltf.ok()) << gltf.error().message;
  ASSERT_TRUE(glb.ok()) << glb.error().message;
  ExpectSameScene(*gltf, *glb);
  ASSERT_EQ(gltf->nodes.size(), 4u);
  EXPECT_EQ(gltf->nodes[3].name, "J1");
  EXPECT_EQ(gltf->nodes[3].parent, 2);
  const GltfPrimitive& triangle = gltf->meshes[0].primitives[0];
  EXPECT_EQ(triangle.positions, (MatX3d(3, 3) << 0, 0, 0, 1, 0, 0, 0, 1, 0).finished());
  EXPECT_EQ(triangle.joints.row(1),
            (Eigen::Matrix<int, 1, 8>() << 0, 1, 0, 0, 0, 0, 0, 0).finished());
  EXPECT_EQ(triangle.weights(1, 1), 0.5);
  EXPECT_EQ(gltf->skins[0].inverse_bind_matrices[1](1, 3), -1.0);
  EXPECT_EQ(gltf->animations[0].name, "Bend");
  EXPECT_EQ(gltf->animations[0].channels[0].values(1, 2), 0.70710676908493042);  // float
}

TEST(GltfReaderCorpus, ParseGltfReadsBytesInMemoryLikeTheFile) {
  for (const std::string name : {"valid.gltf", "valid.glb"}) {
    const Result<std::string> bytes = ReadFileBytes(CorpusPath(name));
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    const Result<GltfScene> from_file = ReadGltf(CorpusPath(name));
    const Result<GltfScene> from_bytes = ParseGltf(*bytes, "/nowhere/" + name);
    ASSERT_TRUE(from_file.ok()) << from_file.error().message;
    ASSERT_TRUE(from_bytes.ok()) << from_bytes.error().message;
    ExpectSameScene(*from_file, *from_bytes);
  }
  const Result<GltfScene> bad = ParseGltf("glTF", "/nowhere/memory.glb");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind("memory.glb: ", 0), 0u) << bad.error().message;
}

// ---- Small files written by the tests ----

class GltfReaderTest : public ::testing::Test {
 protected:
  Result<GltfScene> Read(const GltfBuilder& builder, const std::string& name = "test.gltf") {
    return ReadGltf(WriteTestFile(dir_, name, builder.Text()));
  }
  std::string dir_ = testing::MakeTempDir("gltf-reader");
};

// One triangle in an embedded base64 buffer, with interleaved attributes and quantised data.
TEST_F(GltfReaderTest, DataUriTriangleWithInterleavedAndNormalizedAttributes) {
  GltfBuilder builder;
  // Interleaved: position (3 floats) then normal (3 floats), byteStride 24.
  const int vertices =
      builder.AddView(Bytes<float>({0, 0, 0, 0, 0, 1, 2, 0, 0, 0, 0, 1, 0, 3, 0, 0, 0, 1}), 24);
  builder.AddAccessor(vertices, kFloat, 3, "VEC3");      // 0: POSITION
  builder.AddAccessor(vertices, kFloat, 3, "VEC3", 12);  // 1: NORMAL
  builder.AddAccessor(builder.AddView(Bytes<uint16_t>({0, 0, 65535, 0, 0, 32768})), kUnsignedShort,
                      3, "VEC2", 0, true);  // 2: TEXCOORD_0
  builder.AddAccessor(builder.AddView(Bytes<uint16_t>({0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0})),
                      kUnsignedShort, 3, "VEC4");  // 3: JOINTS_0
  builder.AddAccessor(builder.AddView(Bytes<uint8_t>({255, 0, 0, 0, 51, 204, 0, 0, 255, 0, 0, 0})),
                      kUnsignedByte, 3, "VEC4", 0, true);  // 4: WEIGHTS_0
  builder.AddAccessor(builder.AddView(Bytes<uint8_t>({0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0})),
                      kUnsignedByte, 3, "VEC4");  // 5: JOINTS_1
  builder.AddAccessor(builder.AddView(Bytes<float>({0, 0, 0, 0, 0, 0, 0, 0.25f, 0, 0, 0, 0})),
                      kFloat, 3, "VEC4");  // 6: WEIGHTS_1
  builder.json.update(nlohmann::json::parse(R"({
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2,
        "JOINTS_0": 3, "WEIGHTS_0": 4, "JOINTS_1": 5, "WEIGHTS_1": 6, "COLOR_0": 0}}]}],
    "skins": [{"joints": [1, 2]}],
    "nodes": [{"mesh": 0, "skin": 0}, {"children": [2]}, {}]
  })"));
  const Result<GltfScene> scene = Read(builder);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const GltfPrimitive& primitive = scene->meshes[0].primitives[0];
  EXPECT_EQ(primitive.positions, (MatX3d(3, 3) << 0, 0, 0, 2, 0, 0, 0, 3, 0).finished());
  EXPECT_EQ(primitive.normals, (MatX3d(3, 3) << 0, 0, 1, 0, 0, 1, 0, 0, 1).finished());
  EXPECT_EQ(primitive.uvs(1, 0), 1.0);
  EXPECT_EQ(primitive.uvs(2, 1), 32768.0 / 65535.0);
  // No indices: the vertices in order.
  EXPECT_EQ(primitive.triangles, (MatX3i(1, 3) << 0, 1, 2).finished());
  EXPECT_EQ(primitive.joints.row(0),
            (Eigen::Matrix<int, 1, 8>() << 0, 1, 0, 0, 0, 0, 0, 0).finished());
  EXPECT_EQ(primitive.joints(1, 7), 1);
  EXPECT_EQ(primitive.weights(1, 0), 0.2);  // 51 / 255
  EXPECT_EQ(primitive.weights(1, 1), 0.8);  // 204 / 255
  EXPECT_EQ(primitive.weights(1, 7), 0.25);
  EXPECT_EQ(primitive.weights(0, 0), 1.0);
  // No scenes: every parentless node is a root.
  EXPECT_EQ(scene->scene_roots, (std::vector<int>{0, 1}));
  // No inverseBindMatrices: identity.
  EXPECT_EQ(scene->skins[0].inverse_bind_matrices[1], Eigen::Matrix4d::Identity());
}

TEST_F(GltfReaderTest, SparseAccessorsOverBufferViewsAndZeros) {
  GltfBuilder builder;
  builder.AddView(Bytes<float>({1, 1, 1, 2, 2, 2, 3, 3, 3}));  // 0: dense positions
  builder.AddView(Bytes<uint8_t>({0, 2}));                     // 1: sparse indices
  builder.AddView(Bytes<float>({-1, -2, -3, 7, 8, 9}));        // 2: sparse values
  builder.AddAccessor(0, kFloat, 3, "VEC3");
  builder.AddAccessor(-1, kFloat, 3, "VEC3");  // no bufferView: zeros
  builder.json["accessors"][0]["sparse"] = nlohmann::json::parse(R"(
      {"count": 2, "indices": {"bufferView": 1, "componentType": 5121},
       "values": {"bufferView": 2}})");
  builder.json["accessors"][1]["sparse"] = nlohmann::json::parse(R"(
      {"count": 1, "indices": {"bufferView": 1, "componentType": 5121, "byteOffset": 1},
       "values": {"bufferView": 2, "byteOffset": 12}})");
  builder.json["meshes"] = nlohmann::json::parse(R"([
      {"primitives": [{"attributes": {"POSITION": 0}}]},
      {"primitives": [{"attributes": {"POSITION": 1}}]}])");
  const Result<GltfScene> scene = Read(builder);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->meshes[0].primitives[0].positions,
            (MatX3d(3, 3) << -1, -2, -3, 2, 2, 2, 7, 8, 9).finished());
  EXPECT_EQ(scene->meshes[1].primitives[0].positions,
            (MatX3d(3, 3) << 0, 0, 0, 0, 0, 0, 7, 8, 9).finished());
}

TEST_F(GltfReaderTest, NormalizedRotationKeysAndStep) {
  GltfBuilder builder;
  builder.AddAccessor(builder.AddView(Bytes<float>({0, 0.5f})), kFloat, 2, "SCALAR");  // 0
  builder.AddAccessor(builder.AddView(Bytes<int16_t>({0, 0, 0, 32767, 0, -32768, 0, 0})), kShort, 2,
                      "VEC4", 0, true);                                                       // 1
  builder.AddAccessor(builder.AddView(Bytes<float>({0, 0, 0, 1, 2, 3})), kFloat, 2, "VEC3");  // 2
  builder.json.update(nlohmann::json::parse(R"({
    "nodes": [{"name": "Animated"}],
    "scenes": [{"nodes": [0]}],
    "animations": [{
      "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}},
                   {"sampler": 1, "target": {"node": 0, "path": "weights"}},
                   {"sampler": 1, "target": {"node": 0, "path": "translation"}}],
      "samplers": [{"input": 0, "output": 1},
                   {"input": 0, "output": 2, "interpolation": "STEP"}]}]
  })"));
  const Result<GltfScene> scene = Read(builder);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const std::vector<GltfChannel>& channels = scene->animations[0].channels;
  ASSERT_EQ(channels.size(), 2u);  // the weights channel is left out
  EXPECT_EQ(channels[0].interpolation, GltfInterpolation::kLinear);
  EXPECT_EQ(channels[0].values.row(0), Eigen::RowVector4d(0, 0, 0, 1));
  EXPECT_EQ(channels[0].values.row(1), Eigen::RowVector4d(0, -1, 0, 0));  // max(c / 32767, -1)
  EXPECT_EQ(channels[1].path, GltfPath::kTranslation);
  EXPECT_EQ(channels[1].interpolation, GltfInterpolation::kStep);
  EXPECT_EQ(channels[1].values.row(1), Eigen::RowVector3d(1, 2, 3));
  EXPECT_EQ(scene->scene_roots, std::vector<int>{0});
}

TEST_F(GltfReaderTest, MatrixWithShearIsKeptAndTrsIsDecomposed) {
  GltfBuilder builder;
  // Column-major: x' = x + 0.5 y (shear), translation (1, 2, 3).
  const std::vector<double> shear = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
  // Rotation of 90 degrees about z, scale 2, translation (4, 5, 6).
  const std::vector<double> trs = {0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 4, 5, 6, 1};
  builder.json["nodes"] = nlohmann::json::array();
  builder.json["nodes"].push_back({{"matrix", shear}});
  builder.json["nodes"].push_back({{"matrix", trs}});
  builder.json["nodes"].push_back({{"rotation", {0, 0, 0, 2}}});
  const Result<GltfScene> scene = Read(builder);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_TRUE(scene->nodes[0].has_matrix);
  EXPECT_EQ(scene->nodes[0].matrix(0, 1), 0.5);
  EXPECT_EQ(scene->nodes[0].matrix(2, 3), 3.0);
  EXPECT_EQ(scene->nodes[0].translation, Vec3::Zero());
  EXPECT_FALSE(scene->nodes[1].has_matrix);
  EXPECT_EQ(scene->nodes[1].translation, Vec3(4, 5, 6));
  EXPECT_NEAR((scene->nodes[1].scale - Vec3(2, 2, 2)).norm(), 0, 1e-15);
  EXPECT_LT(RotationAngle(scene->nodes[1].rotation,
                          Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()))),
            1e-15);
  EXPECT_EQ(scene->nodes[1].matrix, Eigen::Matrix4d::Identity());
  EXPECT_EQ(scene->nodes[2].rotation.coeffs(), Quat::Identity().coeffs());  // normalised
}

TEST_F(GltfReaderTest, ExternalBufferNextToTheFile) {
  GltfBuilder builder;
  builder.AddAccessor(builder.AddView(Bytes<float>({0, 0, 0, 1, 0, 0, 0, 1, 0})), kFloat, 3,
                      "VEC3");
  builder.json["meshes"] =
      nlohmann::json::parse(R"([{"primitives": [{"attributes": {"POSITION": 0}}]}])");
  nlohmann::json json = nlohmann::json::parse(builder.Text());
  json["buffers"][0]["uri"] = "with%20space.bin";  // percent-encoded
  WriteTestFile(dir_, "with space.bin", Bytes<float>({0, 0, 0, 1, 0, 0, 0, 1, 0}));
  const Result<GltfScene> scene = ReadGltf(WriteTestFile(dir_, "external.gltf", json.dump()));
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->meshes[0].primitives[0].positions(2, 1), 1.0);
  // A GLB may refer to external buffers too (here without a BIN chunk).
  const Result<GltfScene> glb =
      ReadGltf(WriteTestFile(dir_, "external.glb", testing::MakeGlb(json.dump(), "")));
  ASSERT_TRUE(glb.ok()) << glb.error().message;
  EXPECT_EQ(glb->meshes[0].primitives[0].positions, scene->meshes[0].primitives[0].positions);
}

TEST_F(GltfReaderTest, MaterialExtensionsMayBeRequired) {
  GltfBuilder builder;
  builder.json["extensionsUsed"] = {"KHR_materials_unlit", "KHR_texture_transform"};
  builder.json["extensionsRequired"] = builder.json["extensionsUsed"];
  const Result<GltfScene> scene = Read(builder);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_TRUE(scene->nodes.empty());
  EXPECT_TRUE(scene->scene_roots.empty());
}

}  // namespace
}  // namespace marionette::io
