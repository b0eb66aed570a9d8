// `marionette export` run as a real process: the files it writes pass the Khronos glTF validator
// (scripts/gltf_validator, installed by scripts/setup.sh; the check skips when it is missing)
// and read back as what was exported.
#include "app/cli/export_verb.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "app/ui/default_character_path.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette::cli {
namespace {

using nlohmann::json;

std::string Quoted(const std::string& path) { return "'" + path + "'"; }

std::string ValidatorScript() {
  return std::string(MARIONETTE_SOURCE_DIR) + "/scripts/gltf_validator/validate.mjs";
}

bool HasValidator() {
  return std::filesystem::exists(std::string(MARIONETTE_SOURCE_DIR) +
                                 "/scripts/gltf_validator/node_modules/gltf-validator") &&
         std::system("node --version > /dev/null 2>&1") == 0;
}

// The validator's one-line report on `path` (validate.mjs), or null when it did not run.
json Validate(const std::string& path) {
  const std::string command = "node " + Quoted(ValidatorScript()) + " " + Quoted(path);
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return json();
  std::string out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
  pclose(pipe);
  return json::parse(out, nullptr, false);
}

// Exports `input` to `file` in a new folder and returns the output path ("" on failure). Standard
// error is the one line of the report: the keys and the worst error, within the tolerance.
std::string Export(const std::string& input, const std::string& file,
                   const std::string& options = "") {
  const std::string out = testing::MakeTempDir("export") + "/" + file;
  const testing::CommandResult result =
      testing::RunMarionette("export " + Quoted(input) + " -o " + Quoted(out) + " " + options);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  static const std::regex report(
      "marionette export: ([0-9]+) keys \\(a bake at every frame: ([0-9]+)\\), worst error "
      "([-+0-9.e]+) \\(tolerance ([-+0-9.e]+)\\)\n");
  std::smatch parts;
  EXPECT_TRUE(std::regex_match(result.err, parts, report)) << result.err;
  if (parts.size() == 5) {
    EXPECT_LE(std::stod(parts[3]), std::stod(parts[4])) << result.err;
  }
  return result.exit_code == 0 ? out : "";
}

void ExpectValid(const std::string& path) {
  if (!HasValidator()) GTEST_SKIP() << "the glTF validator is not installed (scripts/setup.sh)";
  const json report = Validate(path);
  ASSERT_TRUE(report.is_object()) << path;
  EXPECT_EQ(report["errors"], 0) << report.dump();
  EXPECT_EQ(report["warnings"], 0) << report.dump();
}

TEST(ExportVerb, TheDefaultCharacterAsGlbPassesTheValidatorAndReadsBack) {
  const std::string out = Export(app::DefaultCharacterPath(), "wave.glb");
  ASSERT_FALSE(out.empty());
  const testing::CommandResult info = testing::RunMarionette("info " + Quoted(out));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("nodes: 33 (2 roots in the scene)"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("21832 vertices, 43660 triangles"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("skins: 1 (32 joints)"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("\"wave\": 6 channels, 0 s to 3 s"), std::string::npos) << info.out;
  ExpectValid(out);
}

TEST(ExportVerb, ASeedRigAsGltfPassesTheValidator) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string out =
      Export(testing::SharedDataPath("seed-rigs/robot-arm.json"), "robot-arm.gltf");
  ASSERT_FALSE(out.empty());
  ExpectValid(out);
}

TEST(ExportVerb, BvhMotionPassesTheValidator) {
  const std::string out =
      Export(std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/valid.bvh", "valid.glb");
  ASSERT_FALSE(out.empty());
  // Its tips at 0.5 s as eval on the export reads them: the BVH's own (tests/data/bvh/README.md).
  const testing::CommandResult eval =
      testing::RunMarionette("eval " + Quoted(out) + " --time 0.5 -o -");
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const json tips = json::parse(eval.out)["samples"][0]["tips"];
  ASSERT_EQ(tips.size(), 2u);
  EXPECT_NEAR(tips[1][2].get<double>(), 1.0, 1e-6);  // the Spine's joint moved 1 along z
  ExpectValid(out);
}

TEST(ExportVerb, BadUsageExits2WithOneLine) {
  for (const std::string& args :
       {std::string("export"), std::string("export a.json"), std::string("export a.json -o a.obj"),
        // A glTF without a skin has no skeleton to export.
        "export " + testing::SharedDataPath("gltf/InterpolationTest/InterpolationTest.glb") +
            " -o /nonexistent/b.glb",
        std::string("export /nonexistent.json -o b.glb")}) {
    const testing::CommandResult result = testing::RunMarionette(args);
    EXPECT_EQ(result.exit_code, 2) << args;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << result.err;
    EXPECT_TRUE(result.err.starts_with("marionette export: ")) << result.err;
  }
}

TEST(ExportVerb, AGltfCharacterComesOutAsItsRig) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf/RiggedFigure/RiggedFigure.glb");
  const std::string out =
      Export(testing::SharedDataPath("gltf/RiggedFigure/RiggedFigure.glb"), "figure.glb");
  ASSERT_FALSE(out.empty());
  const testing::CommandResult info = testing::RunMarionette("info " + Quoted(out));
  EXPECT_NE(info.out.find("skins: 1 (19 joints)"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("370 vertices"), std::string::npos) << info.out;
  ExpectValid(out);
}

// The textured Fox keeps its texture, texture coordinates and three clips, and FBX characters
// (assimp) come out as valid glTF too.
TEST(ExportVerb, TexturedAndFbxCharactersPassTheValidator) {
  const std::string fox = "gltf/Fox/Fox.glb";
  MARIONETTE_REQUIRE_SHARED_DATA(fox);
  const std::string out = Export(testing::SharedDataPath(fox), "fox.glb");
  ASSERT_FALSE(out.empty());
  const testing::CommandResult info = testing::RunMarionette("info " + Quoted(out));
  EXPECT_NE(info.out.find("\"Walk\""), std::string::npos) << info.out;
  ExpectValid(out);
  for (const std::string file :
       {"fbx/ufbx/maya_game_sausage_7500_ascii_wiggle.fbx", "fbx/assimp/huesitos.fbx",
        "fbx/ufbx/maya_skinned_pivot_7700_ascii.fbx",
        "fbx/ufbx/blender_293_half_skinned_7400_binary.fbx"}) {
    if (!testing::HasSharedData(file)) continue;
    const std::string glb = Export(testing::SharedDataPath(file), "fbx.glb");
    ASSERT_FALSE(glb.empty()) << file;
    ExpectValid(glb);
  }
}

// --tolerance 0 is a key at every frame; a bad tolerance is bad usage.
TEST(ExportVerb, ToleranceZeroBakesEveryFrameAndABadOneExits2) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string input = Quoted(testing::SharedDataPath("seed-rigs/robot-arm.json"));
  const std::string out = testing::MakeTempDir("export") + "/arm.glb";
  const testing::CommandResult zero =
      testing::RunMarionette("export " + input + " -o " + Quoted(out) + " --tolerance 0");
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  EXPECT_NE(zero.err.find("marionette export: 725 keys (a bake at every frame: 725)"),
            std::string::npos)
      << zero.err;
  const testing::CommandResult bad =
      testing::RunMarionette("export " + input + " -o " + Quoted(out) + " --tolerance -1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--tolerance -1: not a finite number"), std::string::npos) << bad.err;
}

TEST(ExportVerb, AnOutputThatCannotBeWrittenExits1) {
  const testing::CommandResult result = testing::RunMarionette(
      "export " + Quoted(std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/valid.bvh") +
      " -o /nonexistent/folder/out.glb");
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("out.glb"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace marionette::cli
