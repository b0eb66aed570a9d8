// The real marionette window under X (Xvfb in CI), driven by real X input through xdotool, for
// end-to-end tests: a fixture that starts the editor on a copy of the default character and
// reads its report file (MARIONETTE_REPORT_FILE: where handles, bones and rings are on screen),
// and helpers that evaluate saved keyframe files with `marionette eval`. Skips without a display
// or without xdotool. Each test file includes this once (it defines functions in an anonymous
// namespace).
#pragma once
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
#include <numbers>
#include <sstream>
#include <string>
#include <thread>

#include "app/ui/default_character_path.h"
#include "core/base/math_types.h"
#include "core/edit/open_document.h"
#include "tests/support/run_command.h"
#include "tests/support/test_data.h"

namespace marionette {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

inline bool HasDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && display[0] != '\0';
}

inline bool HasXdotool() { return std::system("command -v xdotool >/dev/null 2>&1") == 0; }

inline std::string Output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
  pclose(pipe);
  return out;
}

inline void Xdo(const std::string& arguments) {
  ASSERT_EQ(std::system(("xdotool " + arguments).c_str()), 0) << "xdotool " << arguments;
}

inline void Sleep(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// The editor on a copy of the default character, with its report file.
class EditorEndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HasDisplay()) GTEST_SKIP() << "no display (scripts/test.sh starts Xvfb)";
    if (!HasXdotool()) GTEST_SKIP() << "xdotool is not installed (scripts/setup.sh installs it)";
    dir_ = testing::MakeTempDir("e2e");
    const fs::path assets = fs::path(app::DefaultCharacterPath()).parent_path();
    for (const auto& entry : fs::directory_iterator(assets)) {
      fs::copy_file(entry.path(), fs::path(dir_) / entry.path().filename());
    }
    keys_ = dir_ + "/wave.keys.json";
    report_ = dir_ + "/report.json";
    BeforeStart();
    ASSERT_NO_FATAL_FAILURE(Start());
    ASSERT_TRUE(WaitFor([](const json& r) { return r["handles"].size() == 4; }));
  }

  // What a test prepares before the editor first starts (its state folder's settings).
  virtual void BeforeStart() {}

  // Starts the editor on the copy and waits for its window, moved to (0, 0) and focused.
  void Start() {
    fs::remove(report_);
    pid_ = fork();
    if (pid_ == 0) {
      setenv("MARIONETTE_REPORT_FILE", report_.c_str(), 1);
      setenv("XDG_CONFIG_HOME", dir_.c_str(), 1);  // recent files stay in the test folder
      setenv("XDG_STATE_HOME", (dir_ + "/state").c_str(), 1);  // and so do recovery files
      std::freopen((dir_ + "/app.log").c_str(), "a", stderr);
      execl(MARIONETTE_EXECUTABLE, MARIONETTE_EXECUTABLE, keys_.c_str(), nullptr);
      _exit(127);
    }
    ASSERT_TRUE(WaitFor([](const json& r) { return r.contains("modal"); }));
    window_ = Output("xdotool search --sync --onlyvisible --name '^Marionette' | head -1");
    while (!window_.empty() && window_.back() == '\n') window_.pop_back();
    ASSERT_FALSE(window_.empty());
    Xdo("windowmove " + window_ + " 0 0");
    Xdo("windowfocus --sync " + window_);
    Sleep(300);
  }

  // SIGKILL: the editor gets no chance to clean up, as in a crash or a power cut.
  void Kill() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

  void TearDown() override {
    if (pid_ > 0 && Running()) Kill();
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
inline Vec3 HandTip(const std::string& keys, double t) {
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

// What `marionette eval` says of a keyframe file at time t: per bone, T_i and the tip.
struct Evaluated {
  std::vector<std::string> names;
  AffineList transforms;
  std::vector<Vec3> tips;
  int Bone(const std::string& name) const {
    for (size_t b = 0; b < names.size(); ++b) {
      if (names[b] == name) return static_cast<int>(b);
    }
    return -1;
  }
};

inline Evaluated Evaluate(const std::string& keys, double t) {
  const testing::CommandResult result = testing::RunMarionette(
      "eval '" + keys + "' --time " + std::to_string(t) + " --no-vertices -o -");
  const json eval = json::parse(result.out);
  Evaluated out;
  const json& sample = eval["samples"][0];
  for (size_t b = 0; b < eval["bones"].size(); ++b) {
    out.names.push_back(eval["bones"][b]["name"]);
    const json& m = sample["bone_transforms"][b];  // 3x4, row-major
    Affine transform = Affine::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) transform.matrix()(r, c) = m[static_cast<size_t>(4 * r + c)];
    }
    out.transforms.push_back(transform);
    const json& tip = sample["tips"][b];
    out.tips.emplace_back(tip[0], tip[1], tip[2]);
  }
  return out;
}

// Whether bone `b` is `ancestor` or below it.
inline bool InSubtree(const rig::Skeleton& skeleton, int b, int ancestor) {
  for (; b >= 0; b = skeleton.bone(b).parent) {
    if (b == ancestor) return true;
  }
  return false;
}

inline json Named(const json& list, const std::string& key, const std::string& value) {
  for (const json& item : list) {
    if (item[key] == value) return item;
  }
  return json();
}

inline std::string Pixel(double x, double y) {
  return std::to_string(static_cast<int>(std::lround(x))) + " " +
         std::to_string(static_cast<int>(std::lround(y)));
}

// Every bone middle on screen, as the report gives it (to compare poses exactly).
inline std::vector<double> Middles(const json& report) {
  std::vector<double> out;
  for (const json& b : report["bones"]) {
    out.push_back(b["x"]);
    out.push_back(b["y"]);
  }
  return out;
}

}  // namespace
}  // namespace marionette
