// The real marionette executable opening its editor window (no CLI verb), run as a process.
// The window test needs a display (the test script starts Xvfb) and skips when there is none.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

struct ProcessResult {
  int exit_code = -1;  // -1 when the process did not exit normally
  std::string output;  // stdout and stderr together
};

// Runs `command` through /bin/sh with a 60 second limit, capturing its output.
ProcessResult RunShell(const std::string& command) {
  ProcessResult result;
  FILE* pipe = popen(("timeout 60 " + command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = pclose(pipe);
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

std::string Executable() { return std::string("'") + MARIONETTE_EXECUTABLE + "'"; }

bool HasDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && display[0] != '\0';
}

TEST(EditorWindowTest, OpensAndExitsCleanlyAfterFrames) {
  if (!HasDisplay()) GTEST_SKIP() << "DISPLAY is not set (scripts/test.sh starts Xvfb)";
  const ProcessResult result = RunShell("env MARIONETTE_EXIT_AFTER_FRAMES=5 " + Executable());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output, "");  // the default character opened without a warning
}

// BVH motion opens as a rig without a mesh: the report lists its two joints' bones.
TEST(EditorWindowTest, OpensBvhMotionAsARigWithoutAMesh) {
  if (!HasDisplay()) GTEST_SKIP() << "DISPLAY is not set (scripts/test.sh starts Xvfb)";
  const std::string report =
      (std::filesystem::temp_directory_path() / "marionette_bvh_report.json").string();
  std::filesystem::remove(report);
  const ProcessResult result =
      RunShell("env MARIONETTE_EXIT_AFTER_FRAMES=5 MARIONETTE_REPORT_FILE='" + report + "' " +
               Executable() + " '" + MARIONETTE_SOURCE_DIR + "/tests/data/bvh/valid.bvh'");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(result.output, "");
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  ASSERT_FALSE(json.is_discarded()) << text.str();
  EXPECT_EQ(json["dirty"], false);
  ASSERT_EQ(json["bones"].size(), 2u);
  EXPECT_EQ(json["bones"][0]["bone"], "Hips");
  EXPECT_EQ(json["bones"][1]["bone"], "Spine");
  EXPECT_LT(json["bones"][1]["y"], json["bones"][0]["y"]);  // the spine stands above the hips
}

// A glTF character opens as its first skin's rig (core/gltf/gltf_rig.h).
TEST(EditorWindowTest, OpensAGltfCharacter) {
  if (!HasDisplay()) GTEST_SKIP() << "DISPLAY is not set (scripts/test.sh starts Xvfb)";
  const std::string file =
      std::string(MARIONETTE_SHARED_DATA) + "/gltf/RiggedFigure/RiggedFigure.glb";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared data not found: " << file;
  const std::string report =
      (std::filesystem::temp_directory_path() / "marionette_gltf_report.json").string();
  std::filesystem::remove(report);
  const ProcessResult result =
      RunShell("env MARIONETTE_EXIT_AFTER_FRAMES=5 MARIONETTE_REPORT_FILE='" + report + "' " +
               Executable() + " '" + file + "'");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  ASSERT_FALSE(json.is_discarded()) << text.str();
  EXPECT_EQ(json["modal"], "");  // opened without warnings
  ASSERT_EQ(json["bones"].size(), 19u);
  EXPECT_EQ(json["bones"][0]["bone"], "torso_joint_1");
}

TEST(EditorWindowTest, AFileThatCannotBeOpenedExits2BeforeAnyWindow) {
  const ProcessResult result = RunShell("env -u DISPLAY MARIONETTE_EXIT_AFTER_FRAMES=5 " +
                                        Executable() + " /nonexistent.json");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("nonexistent.json"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find('\n'), result.output.size() - 1) << result.output;  // one line
}

TEST(EditorWindowTest, WithoutDisplaySaysSoAndExits1) {
  const ProcessResult result =
      RunShell("env -u DISPLAY -u WAYLAND_DISPLAY MARIONETTE_EXIT_AFTER_FRAMES=5 " + Executable());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_EQ(result.output,
            "marionette: cannot open a window (no display? run under Xvfb: xvfb-run marionette)\n");
}

}  // namespace
