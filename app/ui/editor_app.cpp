#include "app/ui/editor_app.h"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "app/ui/key_queue.h"
#include "app/ui/outliner_panel.h"
#include "app/ui/properties_panel.h"
#include "app/ui/shortcuts.h"
#include "app/ui/timeline_panel.h"
#include "core/base/error_location.h"
#include "core/edit/open_document.h"
#include "core/io/keyframe_file.h"

namespace marionette::app {
namespace {

constexpr float kOutlinerWidth = 230;    // window pixels
constexpr float kPropertiesWidth = 290;  // window pixels
constexpr float kStatusHeight = 24;      // window pixels
constexpr float kTimelineShare = 0.26F;  // of the window height, within the bounds below
constexpr float kTimelineMin = 150, kTimelineMax = 320;

struct Layout {
  float top = 0, width = 0, height = 0;  // below the menu bar; the window's size
  float timeline_height = 0;
  float middle_height() const { return height - top - timeline_height - kStatusHeight; }
};

Layout ComputeLayout() {
  const ImGuiIO& io = ImGui::GetIO();
  Layout layout;
  layout.top = ImGui::GetFrameHeight();
  layout.width = io.DisplaySize.x;
  layout.height = io.DisplaySize.y;
  layout.timeline_height = std::clamp(kTimelineShare * layout.height, kTimelineMin, kTimelineMax);
  return layout;
}

// A keyframe file path for saving a document opened from a rig: <folder>/<stem>.keys.json.
std::string SuggestedKeyframePath(const edit::Document& document) {
  const std::filesystem::path path(document.path());
  if (io::IsKeyframeFile(document.path())) return document.path();
  return (path.parent_path() / (path.stem().string() + ".keys.json")).string();
}

}  // namespace

Result<std::unique_ptr<EditorApp>> EditorApp::Create(GLFWwindow* window,
                                                     std::unique_ptr<edit::Document> document) {
  std::unique_ptr<EditorApp> app(new EditorApp());
  app->window_ = window;
  Result<std::unique_ptr<Viewport>> viewport = Viewport::Create(document->rig());
  if (!viewport.ok()) return viewport.error();
  app->viewport_ = std::move(viewport).value();
  app->editor_ = std::make_unique<edit::Editor>(std::move(document));
  app->recent_ = RecentFiles::Load();
  app->UpdateTitle();
  return app;
}

std::string EditorApp::OpenModal() const {
  if (unsaved_open_) return "unsaved-changes";
  if (error_open_) return "error";
  if (browser_.is_open()) return "file-browser";
  return "";
}

bool EditorApp::Frame(double elapsed_seconds) {
  const double start = glfwGetTime();
  if (glfwWindowShouldClose(window_)) {
    glfwSetWindowShouldClose(window_, GLFW_FALSE);
    RequestQuit();
  }
  editor_->AdvancePlayback(elapsed_seconds);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  // Every key pressed since the last frame, even one pressed and released in between. While the
  // viewport's rotate runs, the keys are its own (axis letters, typed degrees, Enter, Esc).
  const std::vector<KeyPress> presses = TakeKeyPresses();
  if (OpenModal().empty() && !ImGui::GetIO().WantTextInput && !viewport_->TakesKeyboard()) {
    for (const KeyPress& press : presses) Dispatch(ShortcutFor(press));
  }
  DrawMenuBar();
  DrawPanels();
  DrawModals();
  ImGui::Render();
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(window_, &fb_width, &fb_height);
  const double scale =
      ImGui::GetIO().DisplaySize.x > 0 ? fb_width / ImGui::GetIO().DisplaySize.x : 1;
  // No full-window clear: the viewport clears its own area and the panels cover the rest.
  if (frame_on_first_draw_) {
    viewport_->FrameSelection(*editor_);
    frame_on_first_draw_ = false;
  }
  viewport_->Render(*editor_, view_, scale, fb_height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(window_);
  UpdateTitle();
  const double frame_ms = 1000 * (glfwGetTime() - start);
  smoothed_frame_ms_ =
      smoothed_frame_ms_ == 0 ? frame_ms : 0.9 * smoothed_frame_ms_ + 0.1 * frame_ms;
  return !quit_;
}

void EditorApp::DrawPanels() {
  const Layout layout = ComputeLayout();
  const float middle = layout.middle_height();
  DrawOutlinerPanel(*editor_, ImVec2(0, layout.top), ImVec2(kOutlinerWidth, middle));
  DrawPropertiesPanel(*editor_, ImVec2(layout.width - kPropertiesWidth, layout.top),
                      ImVec2(kPropertiesWidth, middle));
  DrawTimelinePanel(*editor_, ImVec2(0, layout.top + middle),
                    ImVec2(layout.width, layout.timeline_height));
  DrawStatusBar(layout.height - kStatusHeight, layout.width, kStatusHeight);
  if (OpenModal().empty()) {
    viewport_->HandleInput(*editor_, kOutlinerWidth, layout.top,
                           layout.width - kOutlinerWidth - kPropertiesWidth, middle);
  }
}

void EditorApp::DrawStatusBar(float y, float width, float height) {
  ImGui::SetNextWindowPos(ImVec2(0, y));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                      ImGuiWindowFlags_NoSavedSettings |
                                      ImGuiWindowFlags_NoBringToFrontOnFocus;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 4));
  ImGui::Begin("##status", nullptr, kFlags);
  ImGui::Text("frame %.1f ms", smoothed_frame_ms_);
  ImGui::SameLine(0, 24);
  if (const std::optional<ik::IkResult>& ik = viewport_->last_ik(); ik.has_value()) {
    // While the mouse holds still the solve goes on each frame, and the residual falls.
    ImGui::Text("IK %.0f us, %d iterations, residual %.2g m, %s", 1e6 * ik->seconds, ik->iterations,
                ik->residual,
                ik->stop_reason == ik::StopReason::kConverged ? "reached"
                : editor_->dragging()                         ? "solving..."
                                      : std::string(ik::StopReasonName(ik->stop_reason)).c_str());
  } else {
    ImGui::TextDisabled("IK idle");
  }
  ImGui::SameLine(0, 24);
  if (editor_->skinning == skinning::SkinningMethod::kLinearBlend) {
    ImGui::TextDisabled("LBS skinning");
  } else if (viewport_->nonrigid_bones() == 0) {
    ImGui::TextDisabled("DQS skinning (Alt+K)");
  } else {  // the warning, once for the rig, where the animator looks
    ImGui::TextColored(ImVec4(1.0F, 0.7F, 0.2F, 1.0F),
                       "DQS skinning: %d bones with scale or shear skin their vertices by LBS",
                       viewport_->nonrigid_bones());
  }
  ImGui::SameLine(0, 24);
  ImGui::Text("%s", BaseName(editor_->document().path()).c_str());
  if (editor_->dirty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0F, 0.7F, 0.2F, 1.0F), "* unsaved changes");
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void EditorApp::DrawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  Action action = Action::kNone;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) action = Action::kOpen;
    if (ImGui::BeginMenu("Open Recent", !recent_.files().empty())) {
      for (const std::string& file : recent_.files()) {
        if (ImGui::MenuItem(file.c_str())) {
          pending_path_ = file;
          action = Action::kOpen;
        }
      }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S")) action = Action::kSave;
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) action = Action::kSaveAs;
    ImGui::Separator();
    if (ImGui::MenuItem("Export glTF...")) action = Action::kExport;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) action = Action::kQuit;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, editor_->history().CanUndo()))
      action = Action::kUndo;
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, editor_->history().CanRedo()))
      action = Action::kRedo;
    ImGui::Separator();
    if (ImGui::MenuItem("Insert Keys", "I")) action = Action::kInsertKey;
    if (ImGui::MenuItem("Delete Keys at Frame", "Alt+I")) action = Action::kDeleteKey;
    if (ImGui::MenuItem("Reset Rotation", "Alt+R")) action = Action::kResetRotation;
    ImGui::Separator();
    if (ImGui::MenuItem("Copy Pose", "Ctrl+C")) action = Action::kCopyPose;
    if (ImGui::MenuItem("Paste Pose", "Ctrl+V")) action = Action::kPastePose;
    if (ImGui::MenuItem("Paste Pose Mirrored", "Ctrl+Shift+V")) action = Action::kPastePoseMirrored;
    ImGui::Separator();
    if (ImGui::MenuItem("Add/Remove IK Handle", "Shift+I")) action = Action::kToggleIkHandle;
    if (ImGui::MenuItem("Pin/Unpin IK Handle", "Shift+P")) action = Action::kToggleIkPin;
    ImGui::Separator();
    ImGui::MenuItem("Auto Key", nullptr, &editor_->auto_key);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame Selection", "F")) action = Action::kFrameSelection;
    ImGui::MenuItem("Wireframe", "Alt+Z", &view_.wireframe);
    ImGui::MenuItem("Weight Heat Map", "Alt+W", &view_.heat_map);
    ImGui::MenuItem("Onion Skin", "Alt+O", &view_.onion_skin);
    ImGui::MenuItem("Motion Trail", "Alt+T", &view_.motion_trail);
    ImGui::MenuItem("Bones", nullptr, &view_.bones);
    ImGui::MenuItem("Grid", nullptr, &view_.grid);
    ImGui::Separator();
    if (ImGui::BeginMenu("Skinning")) {
      using skinning::SkinningMethod;
      if (ImGui::MenuItem("Linear Blend (LBS)", "Alt+K",
                          editor_->skinning == SkinningMethod::kLinearBlend)) {
        editor_->skinning = SkinningMethod::kLinearBlend;
      }
      if (ImGui::MenuItem("Dual Quaternion (DQS)", "Alt+K",
                          editor_->skinning == SkinningMethod::kDualQuaternion)) {
        editor_->skinning = SkinningMethod::kDualQuaternion;
      }
      ImGui::EndMenu();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts", "F1")) action = Action::kShowShortcuts;
    if (ImGui::MenuItem("About")) show_about_ = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
  Dispatch(action);
}

void EditorApp::Dispatch(Action action) {
  switch (action) {
    case Action::kNone:
      return;
    case Action::kOpen:
      RequestOpen(pending_path_);
      pending_path_.clear();
      return;
    case Action::kSave:
      Save();
      return;
    case Action::kSaveAs:
      browser_.Open(
          FileBrowser::Mode::kSaveAs,
          std::filesystem::path(SuggestedKeyframePath(editor_->document())).parent_path().string(),
          BaseName(SuggestedKeyframePath(editor_->document())));
      return;
    case Action::kExport: {
      const std::filesystem::path suggested = SuggestedKeyframePath(editor_->document());
      const std::string stem = suggested.filename().string();
      browser_.Open(FileBrowser::Mode::kExport, suggested.parent_path().string(),
                    stem.substr(0, stem.find('.')) + ".glb");
      return;
    }
    case Action::kQuit:
      RequestQuit();
      return;
    default:
      DispatchEdit(action);
      DispatchTimeline(action);
      DispatchView(action);
  }
}

void EditorApp::DispatchEdit(Action action) {
  edit::Editor& e = *editor_;
  const int active = e.selection().active_bone();
  switch (action) {
    case Action::kUndo:
      e.Undo();
      break;
    case Action::kRedo:
      e.Redo();
      break;
    case Action::kInsertKey:
      e.InsertKeys();
      break;
    case Action::kDeleteKey:
      editor_->DeleteKeysAtPlayhead();
      break;
    case Action::kCopyPose:
      e.CopyPose();
      break;
    case Action::kPastePose:
      e.PastePose(false);
      break;
    case Action::kPastePoseMirrored:
      e.PastePose(true);
      break;
    case Action::kResetRotation:
      for (int bone : std::vector<int>(e.selection().bones)) e.ResetBone(bone);
      break;
    case Action::kToggleIkHandle:
      if (active >= 0) e.ToggleHandle(active);
      break;
    case Action::kToggleIkPin:
      if (active >= 0) e.TogglePin(active);
      break;
    case Action::kSelectParent:
      if (const int parent = ParentOfSelection(e); parent >= 0) e.selection().bones = {parent};
      break;
    case Action::kSelectChild:
      if (const int child = FirstChildOfSelection(e); child >= 0) e.selection().bones = {child};
      break;
    default:
      break;
  }
}

void EditorApp::DispatchTimeline(Action action) {
  edit::Editor& e = *editor_;
  switch (action) {
    case Action::kPlayPause:
      e.TogglePlay();
      break;
    case Action::kNextFrame:
      e.StepFrames(1);
      break;
    case Action::kPreviousFrame:
      e.StepFrames(-1);
      break;
    case Action::kNextKey:
      e.JumpToNextKey();
      break;
    case Action::kPreviousKey:
      e.JumpToPreviousKey();
      break;
    case Action::kFirstFrame:
      e.JumpToStart();
      break;
    case Action::kLastFrame:
      e.JumpToEnd();
      break;
    default:
      break;
  }
}

void EditorApp::DispatchView(Action action) {
  switch (action) {
    case Action::kFrameSelection:
      viewport_->FrameSelection(*editor_);
      break;
    case Action::kToggleWireframe:
      view_.wireframe = !view_.wireframe;
      break;
    case Action::kToggleHeatMap:
      view_.heat_map = !view_.heat_map;
      break;
    case Action::kToggleOnionSkin:
      view_.onion_skin = !view_.onion_skin;
      break;
    case Action::kToggleMotionTrail:
      view_.motion_trail = !view_.motion_trail;
      break;
    case Action::kToggleSkinning:
      editor_->skinning = editor_->skinning == skinning::SkinningMethod::kLinearBlend
                              ? skinning::SkinningMethod::kDualQuaternion
                              : skinning::SkinningMethod::kLinearBlend;
      break;
    case Action::kShowShortcuts:
      show_shortcuts_ = true;
      break;
    default:
      break;
  }
}

void EditorApp::RequestQuit() {
  if (editor_->dirty()) {
    pending_ = Pending::kQuit;
    ask_unsaved_ = true;
    return;
  }
  quit_ = true;
}

void EditorApp::RequestOpen(const std::string& path) {
  pending_path_ = path;
  if (editor_->dirty()) {
    pending_ = Pending::kOpen;
    ask_unsaved_ = true;
    return;
  }
  ProceedToOpen(path);
}

void EditorApp::ProceedToOpen(const std::string& path) {
  if (path.empty()) {
    browser_.Open(FileBrowser::Mode::kOpen,
                  std::filesystem::path(editor_->document().path()).parent_path().string());
  } else {
    OpenFile(path);
  }
}

void EditorApp::OpenFile(const std::string& path) {
  Result<edit::OpenedDocument> opened = edit::OpenDocument(path);
  if (!opened.ok()) {
    ShowError(opened.error().message);  // the open document stays as it was
    return;
  }
  Result<std::unique_ptr<Viewport>> viewport = Viewport::Create(opened->document->rig());
  if (!viewport.ok()) {
    ShowError(viewport.error().message);
    return;
  }
  viewport_ = std::move(viewport).value();
  editor_ = std::make_unique<edit::Editor>(std::move(opened->document));
  frame_on_first_draw_ = true;
  recent_.Add(path);
  if (!opened->warnings.empty()) {
    std::string text;
    for (const std::string& w : opened->warnings) text += w + "\n";
    ShowError("Opened with warnings:\n" + text);
  }
}

bool EditorApp::Save() {
  const std::string& path = editor_->document().path();
  if (!io::IsKeyframeFile(path)) {
    Dispatch(Action::kSaveAs);
    return false;
  }
  return SaveTo(path);
}

bool EditorApp::SaveTo(const std::string& path) {
  const Status saved = edit::SaveDocument(editor_->document(), path);
  if (!saved.ok()) {
    ShowError(saved.error().message);
    return false;
  }
  editor_->MarkSaved(path);
  recent_.Add(path);
  return true;
}

void EditorApp::Export(const std::string& path) {
  std::string target = path;
  if (!target.ends_with(".glb") && !target.ends_with(".gltf")) target += ".glb";
  const Status exported = edit::ExportDocument(editor_->document(), target);
  if (!exported.ok()) ShowError(exported.error().message);
}

void EditorApp::ShowError(const std::string& message) {
  error_ = message;
  error_open_ = true;
}

void EditorApp::DrawModals() {
  if (std::optional<std::string> chosen = browser_.Draw(); chosen.has_value()) {
    if (browser_.mode() == FileBrowser::Mode::kOpen) {
      OpenFile(*chosen);
    } else if (browser_.mode() == FileBrowser::Mode::kExport) {
      Export(*chosen);
    } else if (SaveTo(*chosen) && pending_ != Pending::kNone) {
      // Save As asked for by the unsaved-changes prompt: go on with what was asked.
      const Pending pending = pending_;
      pending_ = Pending::kNone;
      if (pending == Pending::kQuit) quit_ = true;
      if (pending == Pending::kOpen) ProceedToOpen(pending_path_);
    }
  }
  DrawUnsavedChangesModal();
  DrawErrorModal();
  DrawShortcutsWindow();
  if (show_about_) {
    ImGui::Begin("About Marionette", &show_about_, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::TextUnformatted(
        "Marionette: a desktop editor for posing and keyframing skinned characters.");
    ImGui::Text("Dear ImGui %s, OpenGL %s", IMGUI_VERSION,
                reinterpret_cast<const char*>(glGetString(GL_VERSION)));
    ImGui::End();
  }
}

void EditorApp::DrawUnsavedChangesModal() {
  constexpr const char* kPopup = "Unsaved changes";
  if (ask_unsaved_) {
    ImGui::OpenPopup(kPopup);
    ask_unsaved_ = false;
  }
  unsaved_open_ = ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!unsaved_open_) return;
  ImGui::Text("Save changes to %s before %s?", BaseName(editor_->document().path()).c_str(),
              pending_ == Pending::kQuit ? "quitting" : "opening another file");
  const bool save = ImGui::Button("Save");
  ImGui::SameLine();
  const bool discard = ImGui::Button("Don't Save");
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || PressedThisFrame(GLFW_KEY_ESCAPE);
  if (save || discard || cancel) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  const Pending pending = pending_;
  if (cancel) pending_ = Pending::kNone;
  if (!(save || discard) || (save && !Save())) return;  // Save As continues in the browser
  pending_ = Pending::kNone;
  if (pending == Pending::kQuit) {
    quit_ = true;
  } else if (pending == Pending::kOpen) {
    ProceedToOpen(pending_path_);
  }
}

void EditorApp::DrawErrorModal() {
  constexpr const char* kPopup = "Error";
  if (error_open_ && !ImGui::IsPopupOpen(kPopup)) ImGui::OpenPopup(kPopup);
  if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 45);
  ImGui::TextUnformatted(error_.c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::Button("OK") || PressedThisFrame(GLFW_KEY_ENTER) ||
      PressedThisFrame(GLFW_KEY_ESCAPE)) {
    error_open_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void EditorApp::DrawShortcutsWindow() {
  if (!show_shortcuts_) return;
  ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_Appearing);
  ImGui::Begin("Shortcuts", &show_shortcuts_);
  if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    for (const Shortcut& s : AllShortcuts()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(s.description);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void EditorApp::UpdateTitle() {
  const std::string title =
      "Marionette - " + BaseName(editor_->document().path()) + (editor_->dirty() ? " *" : "");
  if (title != title_) {
    glfwSetWindowTitle(window_, title.c_str());
    title_ = title;
  }
}

}  // namespace marionette::app
