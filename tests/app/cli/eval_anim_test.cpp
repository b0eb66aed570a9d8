// `marionette eval` on keyframe files (as INPUT and with --anim), run as a real process; the
// expected transforms are forward kinematics of angles worked out here by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/keyframe_file.h"
#include "core/io/seed_rig_reader.h"
#include "core/kinematics/forward_kinematics.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette {
namespace {

namespace fs = std::filesystem;
using animation::Interpolation;
using animation::Key;
using animation::Track;
using nlohmann::json;

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string Quote(const std::string& path) { return "'" + path + "'"; }

void ExpectTransformsEqual(const json& sample, const AffineList& expected) {
  ASSERT_EQ(sample["bone_transforms"].size(), expected.size());
  for (size_t b = 0; b < expected.size(); ++b) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(sample["bone_transforms"][b][static_cast<size_t>(r * 4 + c)].get<double>(),
                    expected[b].matrix()(r, c), 1e-12)
            << "bone " << b << " (" << r << ", " << c << ")";
      }
    }
  }
}

AffineList Fk(const rig::Skeleton& skeleton, const std::vector<Vec3>& xzx) {
  AffineList transforms;
  kinematics::ForwardKinematics(skeleton, kinematics::PoseFromEulerAngles(xzx), &transforms);
  return transforms;
}

// On the robot arm: bone 2 linear 0 -> −90° twist over 2 s, bone 3 step 30° then 60° bend at 1 s,
// bone 4 Catmull-Rom with two keys (0 -> −40° bend over 2 s: both tangents equal the secant, so
// the curve is the straight line), bone 6 one key (constant −90° last twist). Bone 5 has no
// track: the rig's own fk_animation must not be used.
io::KeyframeDocument RobotArmKeys(const std::string& rig_path) {
  io::KeyframeDocument document;
  document.rig_path = rig_path;
  document.clip.tracks = {Track{2,
                                {Key{0, Vec3(0, 0, 0), Interpolation::kLinear},
                                 Key{2, Vec3(-90, 0, 0), Interpolation::kLinear}}},
                          Track{3,
                                {Key{0, Vec3(0, 30, 0), Interpolation::kStep},
                                 Key{1, Vec3(0, 60, 0), Interpolation::kStep}}},
                          Track{4,
                                {Key{0, Vec3(0, 0, 0), Interpolation::kCatmullRom},
                                 Key{2, Vec3(0, -40, 0), Interpolation::kCatmullRom}}},
                          Track{6, {Key{0.5, Vec3(0, 0, -90), Interpolation::kCatmullRom}}}};
  document.handles = {{6, false}};
  return document;
}

std::vector<Vec3> RobotArmAt(double t) {
  const Vec3 zero = Vec3::Zero();
  if (t == 0.5) {
    return {zero, zero, Vec3(-22.5, 0, 0), Vec3(0, 30, 0), Vec3(0, -10, 0), zero, Vec3(0, 0, -90)};
  }
  return {zero, zero, Vec3(-45, 0, 0), Vec3(0, 60, 0), Vec3(0, -20, 0), zero, Vec3(0, 0, -90)};
}

TEST(EvalAnim, RobotArmKeyframeFileMatchesHandAngles) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.json");
  const std::string rig_path = testing::SharedDataPath("seed-rigs/robot-arm.json");
  const io::RigFile seed = io::ReadSeedRig(rig_path).value();
  const std::string dir = testing::MakeTempDir("eval-anim");
  const std::string keys = dir + "/arm.keys.json";
  const std::string relative = fs::relative(rig_path, dir).string();
  ASSERT_TRUE(io::SaveKeyframeFile(keys, RobotArmKeys(relative), seed.rig.skeleton).ok());

  const std::string out = dir + "/out.json";
  testing::CommandResult run =
      testing::RunMarionette("eval " + Quote(keys) + " --time 0.5 --time 1 -o " + Quote(out));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  const json doc = ReadJson(out);
  EXPECT_EQ(doc["input"], "arm.keys.json");
  ASSERT_EQ(doc["samples"].size(), 2u);
  EXPECT_EQ(doc["samples"][0]["time"], 0.5);
  ExpectTransformsEqual(doc["samples"][0], Fk(seed.rig.skeleton, RobotArmAt(0.5)));
  ExpectTransformsEqual(doc["samples"][1], Fk(seed.rig.skeleton, RobotArmAt(1)));
  EXPECT_EQ(doc["samples"][1]["positions"][0].size(), 3u * 4646u);

  // --anim without INPUT, and the rig as INPUT with --anim: the same transforms.
  for (const std::string& args :
       {"eval --anim " + Quote(keys), "eval " + Quote(rig_path) + " --anim " + Quote(keys)}) {
    run = testing::RunMarionette(args + " --time 1 --no-vertices -o -");
    ASSERT_EQ(run.exit_code, 0) << args << ": " << run.err;
    const json anim = json::parse(run.out);
    ExpectTransformsEqual(anim["samples"][0], Fk(seed.rig.skeleton, RobotArmAt(1)));
    EXPECT_FALSE(anim["samples"][0].contains("positions"));
  }
}

// A two-bone seed rig without a mesh (bone_0 at the origin, bone_1 one unit along +x).
const char kTinyRig[] = R"({"bones": [
  {"parent_id": -1, "weight_id": -1, "length": 1,
   "rest_T": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],
   "xzx_min": [-180,-180,-180], "xzx_max": [180,180,180]},
  {"parent_id": 0, "weight_id": -1, "length": 1,
   "rest_T": [[1,0,0,1],[0,1,0,0],[0,0,1,0],[0,0,0,1]],
   "xzx_min": [-180,-180,-180], "xzx_max": [180,180,180]}]})";

// The tiny rig in `dir` and a keyframe file `name` for it: bone_1 bends linearly 0 -> 90° over
// 1 s.
std::string WriteTinyRigAndKeys(const std::string& dir, const std::string& name,
                                rig::Skeleton* skeleton) {
  fs::create_directories(dir + "/rigs");
  WriteText(dir + "/rigs/tiny.json", kTinyRig);
  *skeleton = io::ReadSeedRig(dir + "/rigs/tiny.json").value().rig.skeleton;
  io::KeyframeDocument document;
  document.rig_path = "rigs/tiny.json";
  document.clip.tracks = {Track{1,
                                {Key{0, Vec3(0, 0, 0), Interpolation::kLinear},
                                 Key{1, Vec3(0, 90, 0), Interpolation::kLinear}}}};
  EXPECT_TRUE(io::SaveKeyframeFile(dir + "/" + name, document, *skeleton).ok());
  return dir + "/" + name;
}

TEST(EvalAnim, KeyframeFileAsInputByNameOrByFormat) {
  const std::string dir = testing::MakeTempDir("eval-anim");
  rig::Skeleton skeleton;
  const std::string keys = WriteTinyRigAndKeys(dir, "bend.keys.json", &skeleton);
  fs::copy_file(keys, dir + "/bend.json");  // a plain .json: recognised by its "format"
  const std::vector<Vec3> half_bend = {Vec3::Zero(), Vec3(0, 45, 0)};
  for (const std::string& input : {keys, dir + "/bend.json"}) {
    const testing::CommandResult run =
        testing::RunMarionette("eval " + Quote(input) + " --time 0.5 -o -");
    ASSERT_EQ(run.exit_code, 0) << input << ": " << run.err;
    const json doc = json::parse(run.out);
    EXPECT_EQ(doc["input"], fs::path(input).filename().string());
    ExpectTransformsEqual(doc["samples"][0], Fk(skeleton, half_bend));
  }
  // The rig's tip after a 45° bend of bone_1 about z: (1 + cos 45°, sin 45°, 0).
  const testing::CommandResult run =
      testing::RunMarionette("eval --anim " + Quote(keys) + " --time 0.5 -o -");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json tip = json::parse(run.out)["samples"][0]["tips"][1];
  EXPECT_NEAR(tip[0].get<double>(), 1 + std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(tip[1].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(tip[2].get<double>(), 0, 1e-12);

  const testing::CommandResult info = testing::RunMarionette("info " + Quote(keys));
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("bend.keys.json: keyframe file \"tiny\""), std::string::npos) << info.out;
}

TEST(EvalAnim, DifferentRigWarnsAndMatchesByName) {
  const std::string dir = testing::MakeTempDir("eval-anim");
  rig::Skeleton skeleton;
  const std::string keys = WriteTinyRigAndKeys(dir, "bend.keys.json", &skeleton);
  json file = ReadJson(keys);
  file["rig"]["fingerprint"] = "0123456789abcdef";
  file["tracks"].push_back(json::parse(R"({"bone": "hand", "keys": [
      {"t": 0, "xzx": [1, 2, 3], "interpolation": "linear"},
      {"t": 1, "xzx": [1, 2, 3], "interpolation": "linear"}]})"));
  WriteText(keys, file.dump());
  const testing::CommandResult run =
      testing::RunMarionette("eval --anim " + Quote(keys) + " --time 1 -o -");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err,
            "warning: bend.keys.json: rig.fingerprint: the keys were made for a different rig "
            "(fingerprint 0123456789abcdef, this rig's is " +
                io::SkeletonFingerprint(skeleton) +
                "); tracks and handles are matched by bone name\n"
                "warning: bend.keys.json: tracks[1].bone: \"hand\" is not in the rig; its 2 keys "
                "are left out\n"
                "warning: bend.keys.json: rig bones without a track: \"bone_0\"\n");
  ExpectTransformsEqual(json::parse(run.out)["samples"][0],
                        Fk(skeleton, {Vec3::Zero(), Vec3(0, 90, 0)}));
}

TEST(EvalAnim, UsageErrorsAndBadKeyframeFiles) {
  const std::string dir = testing::MakeTempDir("eval-anim");
  rig::Skeleton skeleton;
  const std::string keys = WriteTinyRigAndKeys(dir, "bend.keys.json", &skeleton);
  testing::CommandResult run = testing::RunMarionette("eval --anim " + Quote(keys) + " --pose " +
                                                      Quote(dir + "/pose.json") + " -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("use either --pose or --anim, not both"), std::string::npos) << run.err;
  run = testing::RunMarionette("eval --anim " + Quote(keys));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("missing -o OUT"), std::string::npos) << run.err;
  run = testing::RunMarionette("eval --anim");
  EXPECT_EQ(run.exit_code, 2);
  run = testing::RunMarionette("eval --help");
  EXPECT_NE(run.out.find("--anim FILE"), std::string::npos) << run.out;

  // A bad key: exit 2, the message names the file and the JSON path.
  json file = ReadJson(keys);
  file["tracks"][0]["keys"][1]["t"] = 0;
  WriteText(dir + "/dup.keys.json", file.dump());
  run = testing::RunMarionette("eval " + Quote(dir + "/dup.keys.json") + " --time 0 -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "marionette eval: dup.keys.json: tracks[0].keys[1].t: duplicate key time 0 (keys[0] "
            "has the same time)\n");
  // The rig it names is missing.
  file = ReadJson(keys);
  file["rig"]["path"] = "rigs/absent.json";
  WriteText(dir + "/norig.keys.json", file.dump());
  run = testing::RunMarionette("eval --anim " + Quote(dir + "/norig.keys.json") + " -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("norig.keys.json: rig.path: rig file \"rigs/absent.json\" not found"),
            std::string::npos)
      << run.err;
  // --anim given a seed rig instead of a keyframe file.
  run = testing::RunMarionette("eval --anim " + Quote(dir + "/rigs/tiny.json") + " -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("tiny.json: format: missing"), std::string::npos) << run.err;
  // A keyframe file naming another keyframe file as its rig.
  file = ReadJson(keys);
  file["rig"]["path"] = "bend.keys.json";
  WriteText(dir + "/loop.keys.json", file.dump());
  run = testing::RunMarionette("eval " + Quote(dir + "/loop.keys.json") + " -o -");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("loop.keys.json: rig.path: \"bend.keys.json\" is a keyframe file, not a "
                         "rig"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace marionette
