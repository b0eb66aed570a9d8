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
#include <numbers>
#include <sstream>
#include <string>
#include <thread>

#include "app/cli/default_character_path.h"
#include "core/base/math_types.h"
#include "core/edit/open_document.h"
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

// --- rotating bones: the R key and the rotation rings ------------------------------------------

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

Evaluated Evaluate(const std::string& keys, double t) {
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
bool InSubtree(const rig::Skeleton& skeleton, int b, int ancestor) {
  for (; b >= 0; b = skeleton.bone(b).parent) {
    if (b == ancestor) return true;
  }
  return false;
}

json Named(const json& list, const std::string& key, const std::string& value) {
  for (const json& item : list) {
    if (item[key] == value) return item;
  }
  return json();
}

std::string Pixel(double x, double y) {
  return std::to_string(static_cast<int>(std::lround(x))) + " " +
         std::to_string(static_cast<int>(std::lround(y)));
}

// Every bone middle on screen, as the report gives it (to compare poses exactly).
std::vector<double> Middles(const json& report) {
  std::vector<double> out;
  for (const json& b : report["bones"]) {
    out.push_back(b["x"]);
    out.push_back(b["y"]);
  }
  return out;
}

class RotateEndToEnd : public EditorEndToEnd {
 protected:
  // Clicks the middle of `bone` and waits until it is the active bone with its rings shown.
  void SelectBone(const std::string& bone) {
    const json middle = Named(Report()["bones"], "bone", bone);
    ASSERT_FALSE(middle.is_null()) << bone;
    Xdo("mousemove --sync " + Pixel(middle["x"], middle["y"]));
    Sleep(100);
    Xdo("click 1");
    ASSERT_TRUE(WaitFor([&](const json& r) {
      return r["active_bone"] == bone && r["rings"].size() == 3;
    })) << Report().dump();
  }

  // Waits for the running rotate's report to satisfy `ready`.
  bool WaitForRotate(const std::function<bool(const json&)>& ready) {
    return WaitFor([&](const json& r) { return ready(r["rotate"]); });
  }
};

TEST_F(RotateEndToEnd, RThenXXThirtyEnterTwistsTheUpperArmByThirtyDegreesAboutItsLocalX) {
  const std::string bone = "upper_arm.L";
  const Evaluated before = Evaluate(keys_, 0);
  const json report_before = Report();
  SelectBone(bone);
  Xdo("key r");
  ASSERT_TRUE(WaitForRotate([](const json& r) {
    return r["active"] == true && r["modal"] == true;
  })) << Report().dump();
  Xdo("key x");
  ASSERT_TRUE(WaitForRotate([](const json& r) { return r["axis"] == "world X"; }));
  Xdo("key x");
  ASSERT_TRUE(WaitForRotate([](const json& r) { return r["axis"] == "local X"; }));
  Xdo("type 30");
  ASSERT_TRUE(WaitForRotate([](const json& r) { return r["degrees"] == 30.0; })) << Report().dump();
  const std::string hint = Report()["rotate"]["hint"];
  std::printf("hint: %s\n", hint.c_str());
  EXPECT_EQ(hint.rfind("Rotate upper_arm.L: 30|° about local X", 0), 0U) << hint;
  EXPECT_EQ(Report()["rotate"]["at_limit"], false);
  Xdo("key Return");
  ASSERT_TRUE(
      WaitFor([](const json& r) { return r["rotate"]["active"] == false && r["dirty"] == true; }));
  Xdo("key i");
  Sleep(200);
  Xdo("key ctrl+s");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; })) << Report().dump();

  // The saved key: θ1 + 30 exactly, and every bone from the upper arm down turned by 30° about
  // the arm's own axis (its joint to its tip, at rest here) through its joint.
  Result<edit::OpenedDocument> saved = edit::OpenDocument(keys_);
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  const rig::Skeleton& skeleton = saved->document->rig().skeleton;
  const int arm = skeleton.FindBone(bone);
  ASSERT_EQ(before.Bone(bone), arm);
  const Vec3 angles = saved->document->PoseAt(0)[static_cast<size_t>(arm)];
  EXPECT_NEAR((angles - Vec3(30, 0, 0)).norm(), 0, 1e-12) << angles.transpose();
  const Evaluated after = Evaluate(keys_, 0);
  const Affine& rest_T = skeleton.bone(arm).rest_T;
  const Vec3 joint = before.transforms[static_cast<size_t>(arm)] * rest_T.translation();
  const Vec3 axis = (before.tips[static_cast<size_t>(arm)] - joint).normalized();
  const Mat3 turn = Eigen::AngleAxisd(30 * std::numbers::pi / 180, axis).toRotationMatrix();
  // T' = T · rest_T · Rx(30°) · rest_T⁻¹ for the arm, by hand.
  Affine rx = Affine::Identity();
  rx.linear() = Eigen::AngleAxisd(30 * std::numbers::pi / 180, Vec3::UnitX()).toRotationMatrix();
  const Affine expected_arm =
      before.transforms[static_cast<size_t>(arm)] * rest_T * rx * rest_T.inverse(Eigen::Isometry);
  EXPECT_TRUE(
      after.transforms[static_cast<size_t>(arm)].matrix().isApprox(expected_arm.matrix(), 1e-6));
  double moved = 0;
  for (int b = 0; b < skeleton.size(); ++b) {
    const size_t i = static_cast<size_t>(b);
    const Vec3 expected = InSubtree(skeleton, b, arm)
                              ? Vec3(joint + turn * (before.tips[i] - joint))
                              : before.tips[i];
    EXPECT_LT((after.tips[i] - expected).norm(), 1e-6) << skeleton.bone(b).name;
    moved = std::max(moved, (after.tips[i] - before.tips[i]).norm());
  }
  std::printf("the twist moved tips below the upper arm by up to %.4f m\n", moved);
  EXPECT_GT(moved, 0.005);  // the hand and fingers hang off the arm's axis
  EXPECT_LT((after.tips[static_cast<size_t>(arm)] - before.tips[static_cast<size_t>(arm)]).norm(),
            1e-9);  // a twist leaves the arm's own tip where it was

  // Ctrl+Z twice (the key, then the rotate) gives back the exact pose; saved, it is the original.
  Xdo("key ctrl+z");
  Sleep(150);
  Xdo("key ctrl+z");
  ASSERT_TRUE(WaitFor([&](const json& r) { return Middles(r) == Middles(report_before); }))
      << Report().dump();
  Xdo("key ctrl+s");
  ASSERT_TRUE(WaitFor([](const json& r) { return r["dirty"] == false; }));
  const Evaluated restored = Evaluate(keys_, 0);
  for (size_t b = 0; b < before.tips.size(); ++b) {
    EXPECT_EQ(restored.tips[b], before.tips[b]) << before.names[b];
    EXPECT_TRUE(restored.transforms[b].matrix() == before.transforms[b].matrix());
  }
}

TEST_F(RotateEndToEnd, DraggingARingIsOneUndoStepAndEscCancelsTheRKey) {
  const json start = Report();
  SelectBone("upper_arm.L");
  const json selected = Report();
  const json ring = Named(selected["rings"], "axis", "Z");
  ASSERT_TRUE(ring["grabbable"].get<bool>()) << selected.dump();
  const double cx = selected["joint"]["x"], cy = selected["joint"]["y"];
  const double x0 = std::lround(ring["x"].get<double>()), y0 = std::lround(ring["y"].get<double>());
  // Round the joint by 40° counter-clockwise on screen, in small steps, at the grab's radius.
  const double radius = std::hypot(x0 - cx, y0 - cy), a0 = std::atan2(cy - y0, x0 - cx);
  Xdo("mousemove --sync " + Pixel(x0, y0));
  Sleep(100);
  Xdo("mousedown 1");
  Sleep(100);
  double x1 = x0, y1 = y0;
  for (int step = 1; step <= 10; ++step) {
    const double a = a0 + step * 4 * std::numbers::pi / 180;
    x1 = std::lround(cx + radius * std::cos(a));
    y1 = std::lround(cy - radius * std::sin(a));
    Xdo("mousemove " + Pixel(x1, y1));
    Sleep(40);
  }
  // The swept angle of the real (whole-pixel) mouse positions round the joint, by hand.
  const double swept = std::atan2((x0 - cx) * (cy - y1) - (cy - y0) * (x1 - cx),
                                  (x0 - cx) * (x1 - cx) + (cy - y0) * (cy - y1)) *
                       180 / std::numbers::pi;
  ASSERT_TRUE(WaitForRotate([&](const json& rot) {
    return rot["active"] == true && rot["modal"] == false && rot["axis"] == "local Z" &&
           std::abs(std::abs(rot["degrees"].get<double>()) - std::abs(swept)) < 1e-6;
  })) << Report().dump()
      << " swept " << swept;
  std::printf("ring drag: %.3f° about local Z (mouse swept %.3f°)\n",
              Report()["rotate"]["degrees"].get<double>(), swept);
  Xdo("mouseup 1");
  ASSERT_TRUE(
      WaitFor([](const json& r) { return r["rotate"]["active"] == false && r["dirty"] == true; }));
  const json arm_before = Named(selected["bones"], "bone", "forearm.L");
  const json arm_after = Named(Report()["bones"], "bone", "forearm.L");
  EXPECT_GT(std::hypot(arm_after["x"].get<double>() - arm_before["x"].get<double>(),
                       arm_after["y"].get<double>() - arm_before["y"].get<double>()),
            5.0);
  // One Ctrl+Z: the exact pose, and nothing left unsaved.
  Xdo("key ctrl+z");
  ASSERT_TRUE(WaitFor([&](const json& r) {
    return Middles(r) == Middles(start) && r["dirty"] == false;
  })) << Report().dump();

  // R, a turn of the mouse, then Esc: the exact pose again, and no undo step.
  Xdo("mousemove --sync " + Pixel(cx + 60, cy));
  Sleep(100);
  Xdo("key r");
  ASSERT_TRUE(WaitForRotate([](const json& rot) { return rot["active"] == true; }));
  for (int step = 1; step <= 6; ++step) {
    const double a = step * 10 * std::numbers::pi / 180;
    Xdo("mousemove " + Pixel(cx + 60 * std::cos(a), cy - 60 * std::sin(a)));
    Sleep(40);
  }
  ASSERT_TRUE(WaitFor([&](const json& r) {
    return std::abs(r["rotate"]["degrees"].get<double>()) > 30 && Middles(r) != Middles(start);
  })) << Report().dump();
  Xdo("key Escape");
  ASSERT_TRUE(WaitFor([&](const json& r) {
    return r["rotate"]["active"] == false && Middles(r) == Middles(start);
  })) << Report().dump();
  EXPECT_EQ(Report()["dirty"], false);  // no undo step was recorded
}

}  // namespace
}  // namespace marionette
