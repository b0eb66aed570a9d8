// `marionette eval` and `info` on glTF files, run as real processes, against values derived by
// hand from the Khronos samples (../shared/data/gltf).
#include "app/cli/gltf_input.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette::cli {
namespace {

using nlohmann::json;

json Eval(const std::string& arguments) {
  const testing::CommandResult result = testing::RunMarionette("eval " + arguments + " -o -");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return json::parse(result.out, nullptr, false);
}

Eigen::RowVector3d Vertex(const json& positions, int v) {
  return Eigen::RowVector3d(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
}

// SimpleSkin (the glTF tutorial's skin): a 1 × 2 strip of 10 vertices on joints 0 (at the origin)
// and 1 (1 up), weights 1, 0.75, 0.5, 0.25, 0 on joint 0 by row. Its one clip turns joint 1 about
// +z: at t = 1 s the key is (0, 0, 0.707, 0.707), exactly 90° once normalised. By hand, with
// J1 v = (0, 1, 0) + Rz(90°)(v − (0, 1, 0)):
//   vertex 9 (0.5, 2, 0), all joint 1:   (0, 1, 0) + (−1, 0.5, 0) = (−1, 1.5, 0)
//   vertex 8 (−0.5, 2, 0), all joint 1:  (0, 1, 0) + (−1, −0.5, 0) = (−1, 0.5, 0)
//   vertex 4 (−0.5, 1, 0), half and half: ((−0.5, 1, 0) + (0, 0.5, 0)) / 2 = (−0.25, 0.75, 0)
TEST(GltfInput, SimpleSkinAtAKeyTimeMatchesTheHandValues) {
  const std::string file = "gltf/SimpleSkin/SimpleSkin.gltf";
  MARIONETTE_REQUIRE_SHARED_DATA(file);
  const json eval = Eval("'" + testing::SharedDataPath(file) + "' --time 1");
  ASSERT_EQ(eval["bones"].size(), 2u);
  EXPECT_EQ(eval["bones"][1]["parent"], 0);
  ASSERT_EQ(eval["meshes"].size(), 1u);
  EXPECT_EQ(eval["meshes"][0]["node"], 0);
  EXPECT_EQ(eval["meshes"][0]["primitive"], 0);
  EXPECT_EQ(eval["meshes"][0]["vertex_count"], 10);
  const json& positions = eval["samples"][0]["positions"][0];
  const double tolerance = 1e-5 * std::sqrt(5.0);  // the strip's box diagonal is √5
  EXPECT_LE((Vertex(positions, 9) - Eigen::RowVector3d(-1, 1.5, 0)).norm(), tolerance);
  EXPECT_LE((Vertex(positions, 8) - Eigen::RowVector3d(-1, 0.5, 0)).norm(), tolerance);
  EXPECT_LE((Vertex(positions, 4) - Eigen::RowVector3d(-0.25, 0.75, 0)).norm(), tolerance);
  // Joint 1's tip (its world position) stays at (0, 1, 0): it turns in place.
  const json& tip = eval["samples"][0]["tips"][1];
  EXPECT_LE((Eigen::RowVector3d(tip[0], tip[1], tip[2]) - Eigen::RowVector3d(0, 1, 0)).norm(),
            tolerance);
}

TEST(GltfInput, RestSampleIsTheBindPose) {
  const std::string file = "gltf/SimpleSkin/SimpleSkin.gltf";
  MARIONETTE_REQUIRE_SHARED_DATA(file);
  const json eval = Eval("'" + testing::SharedDataPath(file) + "'");
  EXPECT_TRUE(eval["samples"][0]["time"].is_null());
  const json& positions = eval["samples"][0]["positions"][0];
  EXPECT_LE((Vertex(positions, 9) - Eigen::RowVector3d(0.5, 2, 0)).norm(), 1e-12);
}

TEST(GltfInput, InfoAndClipErrors) {
  const std::string file = "gltf/SimpleSkin/SimpleSkin.gltf";
  MARIONETTE_REQUIRE_SHARED_DATA(file);
  const std::string path = "'" + testing::SharedDataPath(file) + "'";
  const testing::CommandResult info = testing::RunMarionette("info " + path);
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("skins: 1 (2 joints)"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("1 channels, 0 s to 5.5 s"), std::string::npos) << info.out;
  const testing::CommandResult clip = testing::RunMarionette("eval " + path + " --clip walk -o -");
  EXPECT_EQ(clip.exit_code, 2);
  EXPECT_EQ(clip.err,
            "marionette eval: SimpleSkin.gltf: no clip \"walk\" (the file has: 0 \"\")\n");
  const testing::CommandResult pose =
      testing::RunMarionette("eval " + path + " --pose p.json -o -");
  EXPECT_EQ(pose.exit_code, 2);
}

// The bad files the interchange must refuse (tests/data/gltf and tests/data/bvh, their README.md
// says what is wrong with each), through every verb that reads them: exit 2 and one line that
// names the file, before anything is written.
// --clip and --skin in every verb: info describes the rig they make, export writes every clip,
// eval's --skin keeps that skin's joints and meshes, and a choice the file lacks is one line
// listing what it has (exit 2), in every verb.
TEST(GltfInput, ClipAndSkinWorkInEveryVerb) {
  const std::string fox = "gltf/Fox/Fox.glb",
                    recursive = "gltf/RecursiveSkeletons/RecursiveSkeletons.glb";
  MARIONETTE_REQUIRE_SHARED_DATA(fox);
  MARIONETTE_REQUIRE_SHARED_DATA(recursive);
  const std::string path = "'" + testing::SharedDataPath(fox) + "'";
  const testing::CommandResult info = testing::RunMarionette("info " + path + " --clip Walk");
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("  clips: 3 (0 \"Survey\", 1 \"Walk\", 2 \"Run\"), clip 1 below\n"
                          "  animation: 23 tracks"),
            std::string::npos)
      << info.out;
  const std::string dir = testing::MakeTempDir("clip-and-skin");
  const testing::CommandResult exported =
      testing::RunMarionette("export " + path + " --clip Run -o '" + dir + "/fox.glb'");
  EXPECT_EQ(exported.exit_code, 0) << exported.err;
  const testing::CommandResult again = testing::RunMarionette("info '" + dir + "/fox.glb'");
  EXPECT_NE(again.out.find("animations: 3\n    0 \"Survey\""), std::string::npos) << again.out;
  const json skin5 =
      Eval("'" + testing::SharedDataPath(recursive) + "' --skin 5 --time 0.5 --no-vertices");
  EXPECT_EQ(skin5["bones"].size(), 10u);
  for (const std::string verb : {"info", "eval", "export", "render", "ik", "weights"}) {
    const std::string out = verb == "info"      ? ""
                            : verb == "ik"      ? " --target b_Head_05=0,0,0 -o '" + dir + "/x'"
                            : verb == "weights" ? " -o '" + dir + "/x.dmat'"
                                                : " -o '" + dir + "/x.glb'";
    const std::string clip = verb == "weights" ? " --skin 2" : " --clip Jump";
    const testing::CommandResult bad = testing::RunMarionette(verb + " " + path + clip + out);
    EXPECT_EQ(bad.exit_code, 2) << verb << ": " << bad.err;
    EXPECT_NE(bad.err.find(verb == "weights" ? "Fox.glb: no skin \"2\" (the file has: 0 \"\")"
                                             : "Fox.glb: no clip \"Jump\" (the file has: 0 "
                                               "\"Survey\", 1 \"Walk\", 2 \"Run\")"),
              std::string::npos)
        << verb << ": " << bad.err;
  }
}

TEST(GltfInput, EveryVerbRefusesTheBadFilesWithOneLineAndExit2) {
  const std::string data = std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/";
  const std::string out = testing::MakeTempDir("refused") + "/out.glb";
  for (const std::string name :
       {"gltf/truncated.glb", "gltf/accessor_out_of_bounds.gltf", "gltf/joints_out_of_range.gltf",
        "gltf/node_cycle.gltf", "gltf/nan_animation_key.gltf", "gltf/missing_bin.gltf",
        "bvh/wrong_channel_count.bvh", "bvh/nan_key.bvh", "bvh/truncated.bvh",
        "fbx/truncated_binary.fbx", "fbx/truncated_ascii.fbx", "fbx/not_fbx.fbx"}) {
    const std::string file = "'" + data + name + "'";
    for (const std::string& command :
         {"info " + file, "eval " + file + " -o -", "export " + file + " -o '" + out + "'",
          "ik " + file + " --target a=0,0,0 -o -"}) {
      const testing::CommandResult result = testing::RunMarionette(command);
      EXPECT_EQ(result.exit_code, 2) << command << "\n" << result.err;
      const std::string base = name.substr(name.find('/') + 1);
      EXPECT_NE(result.err.find(base), std::string::npos) << command << "\n" << result.err;
      EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << command << "\n" << result.err;
      EXPECT_EQ(result.out, "") << command;
    }
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace marionette::cli
