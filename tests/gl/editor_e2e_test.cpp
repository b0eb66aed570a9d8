// End to end: the real marionette window under X (Xvfb in CI), driven by real X input through
// xdotool. The app reports where its IK handles and timeline ruler are on screen
// (MARIONETTE_REPORT_FILE); the input itself is real mouse and keyboard events. Skips without a
// display or without xdotool.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "app/cli/default_character_path.h"
#include "core/base/math_types.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

bool HasDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && display[0] != '\0';
}

bool HasXdotool() { return std::system("command -v xdotool >/dev/null 2>&1") == 0; }

std::string Output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
  pclose(pipe);
  return out;
}

void Xdo(const std::string& arguments) {
  ASSERT_EQ(std::system(("xdotool " + arguments).c_str()), 0) << "xdotool " << arguments;
}

void Sleep(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// The editor on a copy of the default character, with its report file.
class EditorEndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HasDisplay()) GTEST_SKIP() << "no display (scripts/test.sh starts Xvfb)";
    if (!HasXdotool()) GTEST_SKIP() << "xdotool is not installed (scripts/setup.sh installs it)";
    dir_ = testing::MakeTempDir("e2e");
    const fs::path assets = fs::path(cli::DefaultCharacterPath()).parent_path();
    for (const auto& entry : fs::directory_iterator(assets)) {
      fs::copy_file(entry.path(), fs::path(dir_) / entry.path().filename());
    }
    keys_ = dir_ + "/wave.keys.json";
    report_ = dir_ + "/report.json";
    pid_ = fork();
    if (pid_ == 0) {
      setenv("MARIONETTE_REPORT_FILE", report_.c_str(), 1);
      setenv("XDG_CONFIG_HOME", dir_.c_str(), 1);  // recent files stay in the test folder
      std::freopen((dir_ + "/app.log").c_str(), "w", stderr);
      execl(MARIONETTE_EXECUTABLE, MARIONETTE_EXECUTABLE, keys_.c_str(), nullptr);
      _exit(127);
    }
    ASSERT_TRUE(WaitFor([](const json& r) { return r["handles"].size() == 4; }));
    window_ = Output("xdotool search --sync --onlyvisible --name '^Marionette' | head -1");
    while (!window_.empty() && window_.back() == '\n') window_.pop_back();
    ASSERT_FALSE(window_.empty());
    Xdo("windowmove " + window_ + " 0 0");
    Xdo("windowfocus --sync " + window_);
    Sleep(300);
  }

  void TearDown() override {
    if (pid_ > 0 && Running()) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }

  bool Running() { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }

  json Report() {
    std::ifstream in(report_);
    std::stringstream text;
    text << in.rdbuf();
    const json report = json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
    return report.is_discarded() ? json() : report;
  }

  // Polls the report until `ready` holds (10 s at most).
  bool WaitFor(const std::function<bool(const json&)>& ready) {
    for (int i = 0; i < 200; ++i) {
      const json report = Report();
      if (!report.is_null() && ready(report)) return true;
      Sleep(50);
    }
    return false;
  }

  json Handle(const json& report, const std::string& bone) {
    for (const json& h : report["handles"]) {
      if (h["bone"] == bone) return h;
    }
    return json();
  }

  // A left-button drag in `steps` small moves, as a hand would make it.
  void Drag(double x0, double y0, double x1, double y1, int steps = 12) {
    Xdo("mousemove --sync " + std::to_string(static_cast<int>(x0)) + " " +
        std::to_string(static_cast<int>(y0)));
    Sleep(100);
    Xdo("mousedown 1");
    Sleep(100);
    for (int s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      Xdo("mousemove " + std::to_string(static_cast<int>(x0 + t * (x1 - x0))) + " " +
          std::to_string(static_cast<int>(y0 + t * (y1 - y0))));
      Sleep(40);
    }
    Sleep(100);
    Xdo("mouseup 1");
    Sleep(200);
  }

  std::string dir_, keys_, report_, window_;
  pid_t pid_ = -1;
};

// hand.L's tip at time t of a keyframe file, by `marionette eval`.
Vec3 HandTip(const std::string& keys, double t) {
  const testing::CommandResult result = testing::RunMarionette(
      "eval '" + keys + "' --time " + std::to_string(t) + " --no-vertices -o -");
  const json eval = json::parse(result.out);
  for (size_t b = 0; b < eval["bones"].size(); ++b) {
    if (eval["bones"][b]["name"] == "hand.L") {
      const json& tip = eval["samples"][0]["tips"][b];
      return Vec3(tip[0], tip[1], tip[2]);
    }
  }
  return Vec3::Constant(std::nan(""));
}

TEST_F(EditorEndToEnd, DragAHandleKeyItSaveItThenUndo) {
  const Vec3 rest_tip = HandTip(keys_, 0);
  const json before = Report();
  const json hand = Handle(before, "hand.L");
  ASSERT_TRUE(hand["visible"].get<bool>());
  const double x0 = hand["x"], y0 = hand["y"];
  // Drag the left hand's handle 60 px right and 50 px up on screen.
  Drag(x0, y0, x0 + 60, y0 - 50);
  ASSERT_TRUE(WaitFor([&](const json& r) {
    const json h = Handle(r, "hand.L");
    return r["dirty"] == true &&
           std::hypot(h["x"].get<double>() - x0, h["y"].get<double>() - y0) > 20;
  })) << Report().dump();
  Xdo("key i");
  Sleep(200);
  Xdo("key ctrl+s");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; })) << Report().dump();

  // The saved file holds a key at frame 0 whose pose moved the tip the way the mouse went.
  const Vec3 moved = HandTip(keys_, 0) - rest_tip;
  const json camera = Report()["camera"];
  const Vec3 right(camera["right"][0], camera["right"][1], camera["right"][2]);
  const Vec3 up(camera["up"][0], camera["up"][1], camera["up"][2]);
  std::printf("hand.L tip moved (%.3f, %.3f, %.3f) m: %.3f m right, %.3f m up on screen\n",
              moved.x(), moved.y(), moved.z(), moved.dot(right), moved.dot(up));
  EXPECT_GT(moved.dot(right), 0.03);
  EXPECT_GT(moved.dot(up), 0.03);
  EXPECT_GT(moved.dot(up) / moved.dot(right), 0.4);  // roughly the drag's 50:60 slant
  EXPECT_LT(moved.dot(up) / moved.dot(right), 2.5);

  // Ctrl+Z twice: the key, then the drag; the handle is back where it was.
  Xdo("key ctrl+z");
  Sleep(150);
  Xdo("key ctrl+z");
  ASSERT_TRUE(WaitFor([&](const json& r) {
    const json h = Handle(r, "hand.L");
    return std::hypot(h["x"].get<double>() - x0, h["y"].get<double>() - y0) < 0.5;
  })) << Report().dump();
  EXPECT_EQ(Report()["dirty"], true);  // back to before the save
}

TEST_F(EditorEndToEnd, ScrubbingTheRulerChangesWhatIsDrawn) {
  const json before = Report();
  const json ruler = before["ruler"];
  const double x33 = ruler["frame0_x"].get<double>() + 34 * ruler["pixels_per_frame"].get<double>();
  const std::string shot0 = dir_ + "/frame0.png", shot34 = dir_ + "/frame34.png";
  ASSERT_EQ(std::system(("import -window root '" + shot0 + "'").c_str()), 0);
  Drag(ruler["frame0_x"].get<double>() + 2, ruler["y"].get<double>(), x33, ruler["y"], 8);
  ASSERT_TRUE(WaitFor([](const json& r) { return r["frame_number"] == 34; })) << Report().dump();
  Sleep(300);
  ASSERT_EQ(std::system(("import -window root '" + shot34 + "'").c_str()), 0);
  // The viewport (between the side panels, above the timeline) differs: the arm is raised.
  const std::string diff = Output("compare -metric AE -fuzz 5% -crop 700x500+260+40 '" + shot0 +
                                  "' '" + shot34 + "' null: 2>&1");
  const double changed = std::atof(diff.c_str());
  std::printf("scrubbing to frame 34 changed %.0f viewport pixels\n", changed);
  EXPECT_GT(changed, 2000);
}

TEST_F(EditorEndToEnd, QuittingWithUnsavedChangesAsksFirst) {
  Xdo("key i");  // a key: the document is now dirty
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == true; }));
  Xdo("key ctrl+q");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["modal"] == "unsaved-changes"; }))
      << Report().dump();
  Sleep(300);
  EXPECT_TRUE(Running());  // it asked instead of quitting
  Xdo("key Escape");       // Cancel
  ASSERT_TRUE(WaitFor([](const json& r) { return r["modal"] == ""; }));
  Sleep(200);
  EXPECT_TRUE(Running());
}

}  // namespace
}  // namespace marionette
