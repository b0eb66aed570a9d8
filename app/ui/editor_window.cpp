#include "app/ui/editor_window.h"

// GLFW_INCLUDE_NONE (set by marionette_gui_deps) keeps <GL/gl.h> out: glad declares OpenGL.
#include <GLFW/glfw3.h>
#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/ui/app_report.h"
#include "app/ui/default_character_path.h"
#include "app/ui/editor_app.h"
#include "app/ui/key_queue.h"
#include "core/base/printable_text.h"
#include "core/edit/open_document.h"
#include "core/io/write_file_atomic.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/transformed_tips.h"

namespace marionette::app {
namespace {

constexpr const char* kWindowTitle = "Marionette";
constexpr int kInitialWidth = 1280;  // screen pixels
constexpr int kInitialHeight = 800;  // screen pixels
constexpr const char* kGlslVersion = "#version 330 core";
// While nothing plays or drags, the loop waits for input between frames. For kSettleFrames
// frames after input it waits at most a 60 Hz frame (Dear ImGui settles hover, focus and layout
// over a frame or two); then up to kIdleWaitSeconds, so an idle editor lays out 4 frames a second
// instead of 60 (autosave, the status bar's messages and the report file follow at that rate),
// and draws none of them unless something on screen changed (EditorApp, FrameChange).
constexpr double kSettleWaitSeconds = 1.0 / 60.0;
constexpr double kIdleWaitSeconds = 0.25;
constexpr int kSettleFrames = 3;
constexpr const char* kNoWindowMessage =
    "marionette: cannot open a window (no display? run under Xvfb: xvfb-run marionette)";

std::optional<long> ExitAfterFramesFromEnvironment() {
  const char* text = std::getenv("MARIONETTE_EXIT_AFTER_FRAMES");
  if (text == nullptr) return std::nullopt;
  char* end = nullptr;
  const long frames = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || frames <= 0) return std::nullopt;
  return frames;
}

GLFWwindow* CreateEditorWindow() {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window =
      glfwCreateWindow(kInitialWidth, kInitialHeight, kWindowTitle, nullptr, nullptr);
  if (window == nullptr) return nullptr;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (gladLoadGL(glfwGetProcAddress) == 0) {
    glfwDestroyWindow(window);
    return nullptr;
  }
  return window;
}

void InitImGui(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working folder; layout is fixed
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0;
  ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true);
  InstallKeyQueue(window);  // after ImGui's callbacks: it passes key events on to them
  ImGui_ImplOpenGL3_Init(kGlslVersion);
}

void ShutdownImGui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

// Writes the report when it changed (not counting the frame number).
class Reporter {
 public:
  Reporter() {
    const char* path = std::getenv("MARIONETTE_REPORT_FILE");
    if (path != nullptr && *path) path_ = path;
  }
  void Write(EditorApp& app, long frame) {
    if (path_.empty()) return;
    std::string members = ReportMembers(app);
    if (members == last_) return;
    last_ = std::move(members);
    (void)io::WriteFileAtomic(path_, ReportJson(frame, app));
  }

 private:
  std::string path_, last_;
};

void RunEventLoop(EditorApp& app, std::optional<long> exit_after_frames) {
  Reporter reporter;
  double last = glfwGetTime();
  int settle = kSettleFrames;  // frames left at the settle rate
  for (long frame = 0;; ++frame) {
    if (exit_after_frames && frame >= *exit_after_frames) break;
    if (app.editor().timeline().playing() || app.editor().dragging()) {
      glfwPollEvents();
      settle = kSettleFrames;
    } else {
      const double wait = settle > 0 ? kSettleWaitSeconds : kIdleWaitSeconds;
      const double before = glfwGetTime();
      glfwWaitEventsTimeout(wait);
      // Woken before the timeout: input (or a window event) arrived.
      settle = glfwGetTime() - before < 0.9 * wait ? kSettleFrames : std::max(0, settle - 1);
    }
    const double now = glfwGetTime();
    const bool keep_going = app.Frame(now - last);
    last = now;
    reporter.Write(app, frame);
    if (!keep_going) break;
  }
}

struct Stats {
  double mean = 0, median = 0, p95 = 0, max = 0;
};

Stats Summarize(std::vector<double> values) {
  Stats s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  for (double v : values) s.mean += v / static_cast<double>(values.size());
  s.median = values[values.size() / 2];
  s.p95 = values[std::min(values.size() - 1, values.size() * 95 / 100)];
  s.max = values.back();
  return s;
}

// CPU seconds of every thread of the process (the editor's and the GL driver's), for the
// benchmark's CPU time per frame: steadier than wall time on a loaded machine.
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Playback frames, then frames of a hand's IK handle dragged around a circle.
void RunBenchmark(GLFWwindow* window, EditorApp& app, int frames) {
  glfwSwapInterval(0);
  edit::Editor& editor = app.editor();
  const rig::Skeleton& skeleton = editor.document().rig().skeleton;
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  std::vector<double> play_ms, drag_ms, ik_us;
  editor.Play();
  double last = glfwGetTime();
  const double play_cpu = ProcessCpuSeconds();
  for (int f = 0; f < frames; ++f) {
    glfwPollEvents();
    const double now = glfwGetTime();
    app.Frame(now - last);
    play_ms.push_back(1000 * (glfwGetTime() - now));
    last = now;
  }
  const double play_cpu_ms = 1000 * (ProcessCpuSeconds() - play_cpu) / frames;
  editor.Pause();
  int bone = -1;
  for (const rig::IkHandleSetup& handle : editor.document().state().handles) {
    if (!handle.pinned && bone < 0) bone = handle.bone;
  }
  if (bone >= 0) {
    const AffineList transforms = editor.CurrentTransforms();
    const Vec3 start = kinematics::TransformedTips(skeleton, transforms)[static_cast<size_t>(bone)];
    const double radius = 0.05 * skeleton.RestSize();
    editor.BeginIkDrag(bone);
    for (int f = 0; f < frames; ++f) {
      glfwPollEvents();
      const double now = glfwGetTime();
      const double angle = 6.283185307179586 * f / 120.0;
      const Vec3 target = start + radius * Vec3(std::cos(angle) - 1, std::sin(angle), 0);
      ik_us.push_back(1e6 * editor.UpdateIkDrag(target).seconds);
      app.Frame(glfwGetTime() - last);
      drag_ms.push_back(1000 * (glfwGetTime() - now));
      last = now;
    }
    editor.CancelDrag();
  }
  const Stats play = Summarize(play_ms), drag = Summarize(drag_ms), ik = Summarize(ik_us);
  std::printf("benchmark: %dx%d, %d vertices, %d bones, renderer %s\n", width, height,
              editor.document().rig().mesh.vertex_count(), skeleton.size(),
              reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
  std::printf(
      "playback: %d frames, frame ms mean %.2f median %.2f p95 %.2f max %.2f; CPU ms per frame "
      "%.2f (all threads)\n",
      frames, play.mean, play.median, play.p95, play.max, play_cpu_ms);
  if (bone >= 0) {
    std::printf(
        "IK drag (%s): %d frames, frame ms mean %.2f median %.2f p95 %.2f max %.2f; "
        "IK us mean %.1f median %.1f p95 %.1f max %.1f\n",
        skeleton.bone(bone).name.c_str(), frames, drag.mean, drag.median, drag.p95, drag.max,
        ik.mean, ik.median, ik.p95, ik.max);
  }
}

}  // namespace

int RunEditorWindow(const std::string& file_or_empty, const WindowOptions& options) {
  const std::string file = file_or_empty.empty() ? DefaultCharacterPath() : file_or_empty;
  Result<edit::OpenedDocument> opened = edit::OpenDocument(file);
  if (!opened.ok()) {
    std::fprintf(stderr, "marionette: %s\n", PrintableText(opened.error().message).c_str());
    return 2;
  }
  for (const std::string& warning : opened->warnings) {
    std::fprintf(stderr, "marionette: warning: %s\n", PrintableText(warning).c_str());
  }
  if (glfwInit() == GLFW_FALSE) {
    std::fprintf(stderr, "%s\n", kNoWindowMessage);
    return 1;
  }
  GLFWwindow* window = CreateEditorWindow();
  if (window == nullptr) {
    glfwTerminate();
    std::fprintf(stderr, "%s\n", kNoWindowMessage);
    return 1;
  }
  InitImGui(window);
  int code = 0;
  {
    Result<std::unique_ptr<EditorApp>> app = EditorApp::Create(window, std::move(opened->document));
    if (!app.ok()) {
      std::fprintf(stderr, "marionette: %s\n", PrintableText(app.error().message).c_str());
      code = 1;
    } else if (options.benchmark_frames > 0) {
      RunBenchmark(window, **app, options.benchmark_frames);
    } else {
      RunEventLoop(**app, ExitAfterFramesFromEnvironment());
    }
  }
  ShutdownImGui();
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace marionette::app
