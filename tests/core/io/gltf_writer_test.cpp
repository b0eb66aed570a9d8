// The glTF writer: the GLB container and the .gltf text, read back by the project's own reader.
#include "core/io/gltf_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/io/gltf_reader.h"
#include "tests/support/gltf_scenes.h"
#include "tests/support/matchers.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

using testing::IsNearPoint;
using testing::IsNearRotation;

MatX3i TrianglesOf(const GltfScene& scene) { return scene.meshes[0].primitives[0].triangles; }

uint32_t Word(const std::string& bytes, size_t at) {
  uint32_t value = 0;
  std::memcpy(&value, bytes.data() + at, 4);
  return value;
}

// The GLB header (glTF 2.0 spec §4.4): magic "glTF", version 2, the whole length; then the JSON
// chunk, then the BIN chunk, each 4-byte aligned.
TEST(GltfWriter, GlbHasTheHeaderAndTwoAlignedChunks) {
  const std::string bytes = GltfBytes(testing::TwoJointScene(), true);
  ASSERT_GE(bytes.size(), 28u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(Word(bytes, 4), 2u);
  EXPECT_EQ(Word(bytes, 8), bytes.size());
  const uint32_t json_length = Word(bytes, 12);
  EXPECT_EQ(Word(bytes, 16), 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(json_length % 4, 0u);
  const size_t bin = 20 + json_length;
  EXPECT_EQ(Word(bytes, bin + 4), 0x004E4942u);  // "BIN\0"
  EXPECT_EQ(Word(bytes, bin) % 4, 0u);
  EXPECT_EQ(bin + 8 + Word(bytes, bin), bytes.size());
}

TEST(GltfWriter, TextEmbedsItsBufferAsABase64DataUri) {
  const std::string text = GltfBytes(testing::TwoJointScene(), false);
  EXPECT_EQ(text.front(), '{');
  EXPECT_NE(text.find("data:application/octet-stream;base64,"), std::string::npos)
      << text.substr(0, 400);
}

// TwoJointScene with a third vertex (1, 2, 0) on joint 1 and one triangle, so that the mesh is
// a valid triangle list.
GltfScene TwoJointSceneWithATriangle() {
  GltfScene scene = testing::TwoJointScene();
  GltfPrimitive& p = scene.meshes.at(0).primitives.at(0);
  p.positions.conservativeResize(3, 3);
  p.positions.row(2) << 1, 2, 0;
  if (p.joints.rows() > 0) {
    p.joints.conservativeResize(3, 8);
    p.joints.row(2).setZero();
    p.joints(2, 0) = 1;
    p.weights.conservativeResize(3, 8);
    p.weights.row(2).setZero();
    p.weights(2, 0) = 1;
  }
  p.triangles = MatX3i(1, 3);
  p.triangles << 0, 1, 2;
  return scene;
}

// Written and read back, both forms give the scene's nodes, skin, mesh and animation.
TEST(GltfWriter, BothFormsReadBackAsTheSameScene) {
  const GltfScene scene = TwoJointSceneWithATriangle();
  const std::string dir = testing::MakeTempDir("gltf-writer");
  for (const char* name : {"two.glb", "two.gltf"}) {
    const std::string path = dir + "/" + name;
    ASSERT_TRUE(WriteGltf(scene, path).ok()) << name;
    const Result<GltfScene> read = ReadGltf(path);
    ASSERT_TRUE(read.ok()) << read.error().message;
    ASSERT_EQ(read->nodes.size(), scene.nodes.size()) << name;
    for (size_t n = 0; n < scene.nodes.size(); ++n) {
      EXPECT_THAT(read->nodes[n].translation, IsNearPoint(scene.nodes[n].translation, 1e-6));
      EXPECT_THAT(read->nodes[n].rotation, IsNearRotation(scene.nodes[n].rotation, 1e-6));
      EXPECT_EQ(read->nodes[n].parent, scene.nodes[n].parent);
    }
    ASSERT_EQ(read->skins.size(), 1u);
    EXPECT_EQ(read->skins[0].joints, scene.skins[0].joints);
    const GltfPrimitive& primitive = read->meshes.at(0).primitives.at(0);
    ASSERT_EQ(primitive.positions.rows(), 3);
    EXPECT_THAT(Vec3(primitive.positions.row(0)), IsNearPoint(Vec3(1, 3, 0), 1e-6));
    EXPECT_EQ(primitive.triangles, TrianglesOf(scene));
    ASSERT_EQ(read->animations.size(), 1u);
    EXPECT_EQ(read->animations[0].name, "turn");
  }
}

TEST(GltfWriter, AFailedWriteNamesTheFileAndLeavesNothing) {
  const Status status = WriteGltf(testing::TwoJointScene(), "/nonexistent-dir/two.glb");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("two.glb"), std::string::npos) << status.error().message;
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-dir/two.glb"));
}

}  // namespace
}  // namespace marionette::io
