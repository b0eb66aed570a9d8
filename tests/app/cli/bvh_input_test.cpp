// Every verb opens BVH motion capture as a rig and clip (io::BvhRig): `eval` and `info` on the
// hand-written tests/data/bvh/valid.bvh, run as real processes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "core/base/math_types.h"
#include "tests/support/run_command.h"

namespace marionette::cli {
namespace {

using nlohmann::json;

std::string ValidBvh() { return std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/valid.bvh"; }

Vec3 Point(const json& p) { return Vec3(p[0], p[1], p[2]); }

// tests/data/bvh/README.md: at 0.5 s the root has moved 1 along z and the spine has turned 90°
// about z, so the spine's tip is at (−0.5, 1.5, 1); halfway, the root is 0.5 along z.
TEST(BvhInput, EvalOnBvhFollowsTheFramesAndTheRootPosition) {
  const testing::CommandResult result =
      testing::RunMarionette("eval '" + ValidBvh() + "' --time 0.5 --time 0.25 -o -");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json eval = json::parse(result.out, nullptr, false);
  ASSERT_EQ(eval["bones"].size(), 2u);
  EXPECT_EQ(eval["bones"][1]["name"], "Spine");
  EXPECT_EQ(eval["meshes"].size(), 0u);
  const json& at_key = eval["samples"][0]["tips"];
  EXPECT_NEAR((Point(at_key[0]) - Vec3(0, 1.5, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((Point(at_key[1]) - Vec3(-0.5, 1.5, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((Point(eval["samples"][1]["tips"][0]) - Vec3(0, 1.5, 0.5)).norm(), 0, 1e-12);
}

TEST(BvhInput, InfoOnBvhSaysWhatItHolds) {
  const testing::CommandResult result = testing::RunMarionette("info '" + ValidBvh() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("valid.bvh: BVH motion \"valid\"\n  skeleton: 2 bones (1 root)"),
            std::string::npos)
      << result.out;
  EXPECT_NE(
      result.out.find("animation: 2 tracks, 4 keys, 0 s to 0.5 s, 1 translation track (2 keys)\n"
                      "  frames: 0 to 1 at 2 fps\n"),
      std::string::npos)
      << result.out;
  EXPECT_NE(result.out.find("0 Hips  parent none, length 0.5, θ1 free, θ2 free, θ3 free"),
            std::string::npos)
      << result.out;
}

TEST(BvhInput, ABvhWithAWrongChannelCountIsBadInput) {
  const std::string file =
      std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/bvh/wrong_channel_count.bvh";
  for (const char* verb : {"info", "eval"}) {
    const testing::CommandResult result = testing::RunMarionette(
        std::string(verb) + " '" + file + "'" + (verb[0] == 'e' ? " -o -" : ""));
    EXPECT_EQ(result.exit_code, 2) << verb;
    EXPECT_NE(result.err.find("wrong_channel_count.bvh: line "), std::string::npos) << result.err;
  }
}

}  // namespace
}  // namespace marionette::cli
