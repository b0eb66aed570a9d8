#include "core/gltf/rig_materials.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/gltf/gltf_rig.h"
#include "core/io/gltf_writer.h"
#include "tests/support/gltf_scenes.h"
#include "tests/support/test_data.h"

namespace marionette::gltf {
namespace {

// Fox.glb embeds one 1024 × 1024 PNG (26,764 bytes, buffer view 7) that its one material,
// "fox_material", samples on TEXCOORD_0.
TEST(RigMaterials, FoxOpensWithItsTextureDecodedAndItsTextureCoordinates) {
  const std::string path = "gltf/Fox/Fox.glb";
  if (!testing::HasSharedData(path)) GTEST_SKIP() << path << " not found";
  const Result<io::RigFile> fox = ReadGltfRig(testing::SharedDataPath(path));
  ASSERT_TRUE(fox.ok()) << fox.error().message;
  const rig::Rig& rig = fox->rig;
  ASSERT_EQ(rig.materials.size(), 1u);
  EXPECT_EQ(rig.materials[0].name, "fox_material");
  EXPECT_EQ(rig.materials[0].base_color, Eigen::Vector4d::Ones());
  ASSERT_EQ(rig.materials[0].texture, 0);
  ASSERT_EQ(rig.textures.size(), 1u);
  EXPECT_EQ(rig.textures[0]->encoded.size(), 26764u);
  EXPECT_EQ(rig.textures[0]->mime_type, "image/png");
  EXPECT_EQ(rig.textures[0]->image.width, 1024);
  EXPECT_EQ(rig.textures[0]->image.height, 1024);
  EXPECT_EQ(rig.mesh.uvs.rows(), rig.mesh.vertex_count());
  EXPECT_EQ(rig.mesh.triangle_materials, std::vector<int>(rig.mesh.triangle_count(), 0));
  for (const std::string& warning : fox->warnings) {
    EXPECT_EQ(warning.find("image"), std::string::npos) << warning;
  }
}

// The quad written as .glb and read back: texels, texture coordinates and material as built.
TEST(RigMaterials, AWrittenTextureComesBackTexelForTexel) {
  const std::string path = testing::MakeTempDir("materials") + "/quad.glb";
  ASSERT_TRUE(io::WriteGltf(testing::TexturedQuadScene(), path).ok());
  const Result<io::RigFile> quad = ReadGltfRig(path);
  ASSERT_TRUE(quad.ok()) << quad.error().message;
  ASSERT_EQ(quad->rig.textures.size(), 1u);
  EXPECT_EQ(quad->rig.textures[0]->image.pixels, testing::kQuadTexels);
  EXPECT_EQ(quad->rig.mesh.uvs, testing::TexturedQuadScene().meshes[0].primitives[0].uvs);
  EXPECT_EQ(quad->rig.materials[0].name, "checker");
  EXPECT_TRUE(quad->warnings.empty()) << quad->warnings.front();
}

// The quad as .gltf whose image is the file `uri` beside it.
std::string QuadWithImageFile(const std::string& folder, const std::string& uri) {
  const std::string path = folder + "/quad.gltf";
  EXPECT_TRUE(io::WriteGltf(testing::TexturedQuadScene(), path).ok());
  std::ifstream in(path);
  nlohmann::json json = nlohmann::json::parse(in);
  json["images"][0] = {{"uri", uri}};
  std::ofstream(path) << json.dump();
  return path;
}

// A texture that is missing or is not an image is one warning naming the file and the image;
// the rig opens, and its material is drawn without the texture.
TEST(RigMaterials, AMissingOrBadTextureIsAWarningAndTheRigOpens) {
  const std::string folder = testing::MakeTempDir("materials");
  const Result<io::RigFile> missing = ReadGltfRig(QuadWithImageFile(folder, "missing.png"));
  ASSERT_TRUE(missing.ok()) << missing.error().message;
  ASSERT_EQ(missing->warnings.size(), 1u);
  EXPECT_EQ(missing->warnings[0],
            "quad.gltf: images[0] (\"missing.png\"): cannot read missing.png; the mesh is drawn "
            "without it");
  EXPECT_TRUE(missing->rig.textures[0]->image.empty());
  EXPECT_EQ(missing->rig.mesh.vertex_count(), 4);

  std::ofstream(folder + "/bad.png") << "this is not a PNG";
  const Result<io::RigFile> bad = ReadGltfRig(QuadWithImageFile(folder, "bad.png"));
  ASSERT_TRUE(bad.ok()) << bad.error().message;
  ASSERT_EQ(bad->warnings.size(), 1u);
  EXPECT_EQ(
      bad->warnings[0].rfind("quad.gltf: images[0] (\"bad.png\"): cannot decode the image (", 0),
      0u)
      << bad->warnings[0];
  EXPECT_TRUE(bad->rig.textures[0]->image.empty());
}

// A texture on TEXCOORD_1, which is not read, is a warning, not a wrong texture.
TEST(RigMaterials, ATextureOnOtherCoordinatesIsDrawnWithoutIt) {
  io::GltfScene scene = testing::TexturedQuadScene();
  scene.materials[0].texcoord = 1;
  std::vector<std::string> warnings;
  const RigMaterials materials = ReadRigMaterials(scene, &warnings);
  EXPECT_EQ(materials.materials[0].texture, -1);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "materials[0] (\"checker\"): the base colour texture uses TEXCOORD_1, which is not "
            "read; the mesh is drawn without it");
}

}  // namespace
}  // namespace marionette::gltf
