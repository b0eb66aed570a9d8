// The generated default character, found and opened by the real executable's verbs.
#include "app/ui/default_character_path.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/run_command.h"

namespace marionette::app {
namespace {

std::string Quoted(const std::string& path) { return "'" + path + "'"; }

TEST(DefaultCharacterPath, FindsTheGeneratedKeyframeFile) {
  const std::string path = DefaultCharacterPath();
  EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
  EXPECT_TRUE(path.ends_with("default_character/wave.keys.json")) << path;
}

TEST(DefaultCharacterPath, InfoDescribesItWithoutWarnings) {
  const testing::CommandResult result =
      testing::RunMarionette("info " + Quoted(DefaultCharacterPath()));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");  // the keys' fingerprint matches the written rig
  EXPECT_NE(result.out.find("skeleton: 32 bones (1 root)"), std::string::npos) << result.out;
  EXPECT_NE(
      result.out.find("IK handles: hand.L (chain 3) hand.R (chain 3) foot.L (planted, chain 2) "
                      "foot.R (planted, chain 2)"),
      std::string::npos);
  EXPECT_NE(result.out.find("0 vertices without weight"), std::string::npos);
  EXPECT_NE(result.out.find("animation: 6 tracks, 42 keys, 0 s to 3 s"), std::string::npos);
}

TEST(DefaultCharacterPath, EvalPlaysTheWave) {
  const testing::CommandResult result = testing::RunMarionette(
      "eval " + Quoted(DefaultCharacterPath()) + " --time 0 --time 1.4 --stride 97 -o -");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json eval = nlohmann::json::parse(result.out);
  int hand = -1;
  for (size_t b = 0; b < eval["bones"].size(); ++b) {
    if (eval["bones"][b]["name"] == "hand.R") hand = static_cast<int>(b);
  }
  ASSERT_GE(hand, 0);
  const double rest_y = eval["samples"][0]["tips"][hand][1];
  const double wave_y = eval["samples"][1]["tips"][hand][1];
  EXPECT_LT(rest_y, 1.1);  // hanging at the side
  EXPECT_GT(wave_y, 1.6);  // raised above the shoulder
  const size_t vertices = eval["meshes"][0]["vertex_count"];
  EXPECT_GE(vertices, 10000u);
  EXPECT_EQ(eval["samples"][1]["positions"][0].size(), 3 * ((vertices + 96) / 97));
}

}  // namespace
}  // namespace marionette::app
