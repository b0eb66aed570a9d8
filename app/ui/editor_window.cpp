#include "app/ui/editor_window.h"

// GLFW_INCLUDE_NONE (set by marionette_gui_deps) keeps <GL/gl.h> out: glad declares OpenGL.
#include <GLFW/glfw3.h>
#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/default_character_path.h"
#include "core/edit/open_document.h"

namespace marionette::app {
namespace {

constexpr const char* kWindowTitle = "Marionette";
constexpr int kInitialWidth = 1280;  // screen pixels
constexpr int kInitialHeight = 800;  // screen pixels
constexpr const char* kGlslVersion = "#version 330 core";
constexpr float kClearGrey = 0.16F;  // grey level of the background, 0..1
// Longest wait for input between two frames, seconds: nothing animates yet, so an idle window
// redraws at about 60 Hz even where swapping does not wait for the display (Xvfb).
constexpr double kMaxIdleWaitSeconds = 1.0 / 60.0;
constexpr const char* kNoWindowMessage =
    "marionette: cannot open a window (no display? run under Xvfb: xvfb-run marionette)";

// What the menus and panels read and change during one session of the window.
struct EditorState {
  std::string file;  // the file opened (the default character's when none was named)
  std::unique_ptr<edit::Document> document;
  bool quit_requested = false;
  bool show_about = false;
};

// MARIONETTE_EXIT_AFTER_FRAMES as a positive frame count; nothing when unset or not a number > 0.
std::optional<long> ExitAfterFramesFromEnvironment() {
  const char* text = std::getenv("MARIONETTE_EXIT_AFTER_FRAMES");
  if (text == nullptr) return std::nullopt;
  char* end = nullptr;
  const long frames = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || frames <= 0) return std::nullopt;
  return frames;
}

// A visible window with a current OpenGL 3.3 core context and GL loaded; nullptr on failure
// (the window, if any, is destroyed). glfwInit must have succeeded.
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

// Dear ImGui with the GLFW (input) and OpenGL3 (drawing) backends, bound to `window`.
void InitImGui(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working folder; layout is fixed
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true);
  ImGui_ImplOpenGL3_Init(kGlslVersion);
}

void ShutdownImGui() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

// Global keyboard shortcuts (GLFW key codes, as Dear ImGui 1.86 indexes its keys).
void HandleShortcuts(EditorState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Q, /*repeat=*/false)) state.quit_requested = true;
}

void DrawMainMenuBar(EditorState& state) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) state.quit_requested = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("About")) state.show_about = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

// A small fixed panel in the middle of the window: the open document and what this build can do.
void DrawUnderConstructionPanel(const EditorState& state) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Always, ImVec2(0.5F, 0.5F));
  constexpr ImGuiWindowFlags kFlags =
      ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize;
  ImGui::Begin("Marionette", nullptr, kFlags);
  const edit::Document& document = *state.document;
  ImGui::Text("File: %s", state.file.c_str());
  ImGui::Text("%d bones, %d vertices, %d triangles", document.bone_count(),
              document.rig().mesh.vertex_count(), document.rig().mesh.triangle_count());
  ImGui::Text("%d keys over %.2f s, %d IK handles", document.state().clip.KeyCount(),
              document.state().clip.EndTime() - document.state().clip.StartTime(),
              static_cast<int>(document.state().handles.size()));
  ImGui::TextUnformatted("The viewport is under construction.");
  ImGui::TextUnformatted("The command line verbs work today: marionette eval, ik, info.");
  ImGui::End();
}

void DrawAboutWindow(EditorState& state) {
  if (!state.show_about) return;
  ImGui::Begin("About Marionette", &state.show_about, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted("Marionette: a desktop editor for posing skinned characters.");
  ImGui::Text("Dear ImGui %s, OpenGL %s", IMGUI_VERSION,
              reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  ImGui::End();
}

// One frame: input already polled; builds the UI, clears to dark grey, draws it, presents.
void RenderFrame(GLFWwindow* window, EditorState& state) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  HandleShortcuts(state);
  DrawMainMenuBar(state);
  DrawUnderConstructionPanel(state);
  DrawAboutWindow(state);
  ImGui::Render();

  int width = 0;
  int height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  glViewport(0, 0, width, height);
  glClearColor(kClearGrey, kClearGrey, kClearGrey, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(window);
}

// Runs frames until the window closes, a quit is asked for, or `exit_after_frames` have run.
void RunEventLoop(GLFWwindow* window, EditorState& state, std::optional<long> exit_after_frames) {
  for (long frame = 0; !glfwWindowShouldClose(window) && !state.quit_requested; ++frame) {
    if (exit_after_frames && frame >= *exit_after_frames) break;
    glfwWaitEventsTimeout(kMaxIdleWaitSeconds);
    RenderFrame(window, state);
  }
}

}  // namespace

int RunEditorWindow(const std::string& file_or_empty) {
  const std::string file = file_or_empty.empty() ? cli::DefaultCharacterPath() : file_or_empty;
  Result<edit::OpenedDocument> opened = edit::OpenDocument(file);
  if (!opened.ok()) {
    std::fprintf(stderr, "marionette: %s\n", opened.error().message.c_str());
    return 2;
  }
  for (const std::string& warning : opened->warnings) {
    std::fprintf(stderr, "marionette: warning: %s\n", warning.c_str());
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
  EditorState state{.file = file, .document = std::move(opened->document)};
  RunEventLoop(window, state, ExitAfterFramesFromEnvironment());
  ShutdownImGui();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace marionette::app
