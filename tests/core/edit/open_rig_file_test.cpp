// OpenRigFile: one loader for every kind of file, with its checks, keyframe-file resolution and
// automatic weights only on request.
#include "core/edit/open_rig_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/test_data.h"

namespace marionette::edit {
namespace {

std::string ValidBvh() { return std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/valid.bvh"; }

std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(OpenRigFile, ReadsBvhAsARigWithItsMotion) {
  Result<io::RigFile> input = OpenRigFile(ValidBvh());
  ASSERT_TRUE(input.ok()) << input.error().message;
  EXPECT_EQ(io::RigFileKindName(input->kind), "BVH motion");
  EXPECT_EQ(input->rig.skeleton.size(), 2);
  EXPECT_FALSE(input->rig.has_mesh());
  ASSERT_TRUE(input->range.has_value());
  EXPECT_EQ(input->range->fps, 2.0);
  ASSERT_EQ(input->clip.translations.size(), 1u);  // the root's position channels
  EXPECT_EQ(input->clip.translations[0].keys.size(), 2u);
  EXPECT_EQ(input->path, ValidBvh());
  EXPECT_EQ(input->rig_path, ValidBvh());
}

TEST(OpenRigFile, AMissingFileOrAnUnknownKindIsOneClearError) {
  const std::string dir = testing::MakeTempDir("open-rig");
  const Result<io::RigFile> missing = OpenRigFile(dir + "/arm.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "arm.json: file not found");
  const Result<io::RigFile> obj = OpenRigFile(WriteFile(dir, "foo.obj", "v 0 0 0\n"));
  ASSERT_FALSE(obj.ok());
  EXPECT_EQ(obj.error().message,
            "foo.obj: unsupported file type \".obj\" (expected a seed rig .json, a BVH .bvh, glTF "
            ".gltf/.glb, FBX .fbx or a keyframe file .keys.json)");
}

// A keyframe file without keys that names `rig_path` as its rig.
std::string EmptyKeysFor(const std::string& rig_path) {
  return R"({"format": "marionette-keys", "version": 2, "rig": {"path": ")" + rig_path +
         R"(", "fingerprint": "0123456789abcdef"}, "fps": 24,
            "range": {"start_frame": 0, "end_frame": 10}, "tracks": [], "ik_handles": []})";
}

// A keyframe file naming a rig of a kind Marionette does not open gets the kind error for that rig.
TEST(OpenRigFile, AKeyframeFileNamingAnUnsupportedRigSaysSo) {
  const std::string dir = testing::MakeTempDir("open-rig");
  WriteFile(dir, "arm.obj", "v 0 0 0\n");
  const std::string keys = WriteFile(dir, "walk.keys.json", EmptyKeysFor("arm.obj"));
  const Result<io::RigFile> opened = OpenRigFile(keys);
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.error().message.rfind("arm.obj: unsupported file type \".obj\"", 0), 0u)
      << opened.error().message;
  WriteFile(dir, "other.keys.json", "{}");
  const std::string chained = WriteFile(dir, "chained.json", EmptyKeysFor("other.keys.json"));
  const Result<io::RigFile> twice = OpenRigFile(chained);
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().message,
            "chained.json: rig.path: \"other.keys.json\" is a keyframe file, not a rig");
}

// tests/data/golden/lamp_nod.keys.json names the shared lamp with 2 tracks over frames 0..48.
TEST(OpenRigFile, AKeyframeFileOpensWithTheRigItNamesAndItsOwnRange) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/ikea-lamp.json");
  const std::string keys =
      std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/golden/lamp_nod.keys.json";
  const Result<io::RigFile> opened = OpenRigFile(keys);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  EXPECT_EQ(opened->kind, io::RigFileKind::kKeyframeFile);
  EXPECT_EQ(opened->path, keys);
  EXPECT_EQ(std::filesystem::path(opened->rig_path).filename(), "ikea-lamp.json");
  EXPECT_EQ(opened->clip.tracks.size(), 2u);
  EXPECT_EQ(opened->clip.KeyCount(), 5);
  ASSERT_TRUE(opened->range.has_value());
  EXPECT_EQ(opened->range->end_frame, 48);
  ASSERT_EQ(opened->ik_handles.size(), 1u);
  EXPECT_TRUE(opened->ik_handles[0].position_only);
  EXPECT_TRUE(opened->warnings.empty()) << opened->warnings.front();
}

// The beast has a mesh and no weight file: bone heat runs only when asked for.
TEST(OpenRigFile, AutomaticWeightsOnlyWhenAskedFor) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/beast.json");
  const std::string beast = testing::SharedDataPath("seed-rigs/beast.json");
  const Result<io::RigFile> bare = OpenRigFile(beast);
  ASSERT_TRUE(bare.ok()) << bare.error().message;
  EXPECT_TRUE(bare->rig.weights.empty());
  ASSERT_EQ(bare->warnings.size(), 1u);
  const Result<io::RigFile> weighted =
      OpenRigFile(beast, {.automatic_weights = true, .choice = {}});
  ASSERT_TRUE(weighted.ok()) << weighted.error().message;
  EXPECT_EQ(weighted->rig.weights.vertex_count(), bare->rig.mesh.vertices.rows());
  ASSERT_EQ(weighted->warnings.size(), 2u);
  EXPECT_EQ(weighted->warnings[1], "beast: computed automatic skin weights (bone heat diffusion)");
}

TEST(OpenRigFile, ApplyingABrokenKeyframeFileLeavesTheRigFileAsItWas) {
  const std::string dir = testing::MakeTempDir("open-rig");
  Result<io::RigFile> input = OpenRigFile(ValidBvh());
  ASSERT_TRUE(input.ok());
  const size_t tracks = input->clip.tracks.size();
  const Status status =
      ApplyKeyframeFile(WriteFile(dir, "bad.keys.json", "{\"format\": 1"), &*input);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message.rfind("bad.keys.json: ", 0), 0u) << status.error().message;
  EXPECT_EQ(input->clip.tracks.size(), tracks);
  EXPECT_EQ(input->range->fps, 2.0);
}

}  // namespace
}  // namespace marionette::edit
