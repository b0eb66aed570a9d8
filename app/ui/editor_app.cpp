#include "app/ui/editor_app.h"

#include <glad/gl.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>

#include "app/render/scene_frame_bytes.h"
#include "app/ui/draw_data_bytes.h"
#include "app/ui/graph_editor_widget.h"
#include "app/ui/key_queue.h"
#include "app/ui/menu_bar.h"
#include "app/ui/outliner_panel.h"
#include "app/ui/platform_frame.h"
#include "app/ui/properties_panel.h"
#include "app/ui/shortcuts.h"
#include "app/ui/status_bar.h"
#include "app/ui/timeline_panel.h"
#include "core/base/error_location.h"
#include "core/base/printable_text.h"
#include "core/edit/open_document.h"
#include "core/edit/open_recovery.h"
#include "core/io/keyframe_file.h"
#include "core/io/settings_file.h"
#include "core/io/state_folder.h"
#include "core/io/write_file_atomic.h"

namespace marionette::app {
namespace {

constexpr float kOutlinerWidth = 230;    // window pixels
constexpr float kPropertiesWidth = 290;  // window pixels
constexpr float kStatusHeight = 24;      // window pixels
constexpr float kTimelineShare = 0.26F;  // of the window height, within the bounds below
constexpr float kTimelineMin = 150, kTimelineMax = 320;
constexpr float kGraphShare = 0.4F, kGraphMax = 460;  // the graph editor needs room for values

struct Layout {
  float top = 0, width = 0, height = 0;  // below the menu bar; the window's size
  float timeline_height = 0;
  float middle_height() const { return height - top - timeline_height - kStatusHeight; }
};

Layout ComputeLayout(bool graph_editor) {
  const ImGuiIO& io = ImGui::GetIO();
  Layout layout;
  layout.top = ImGui::GetFrameHeight();
  layout.width = io.DisplaySize.x;
  layout.height = io.DisplaySize.y;
  layout.timeline_height =
      graph_editor ? std::clamp(kGraphShare * layout.height, kTimelineMin, kGraphMax)
                   : std::clamp(kTimelineShare * layout.height, kTimelineMin, kTimelineMax);
  return layout;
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
  // An exposed window shows none of the last presented frame: the next frame is drawn in full.
  glfwSetWindowUserPointer(window, app.get());
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) {
    EditorApp* exposed = static_cast<EditorApp*>(glfwGetWindowUserPointer(w));
    exposed->frame_change_.Invalidate();
    exposed->redraw_.Invalidate();
  });
  app->redraw_ = PartialRedraw(
      PartialRedraw::SuitsRenderer(reinterpret_cast<const char*>(glGetString(GL_RENDERER))));
  io::RemoveStaleTemporaries(app->editor_->document().path());  // a save killed midway
  app->StartAutosave();
  return app;
}

EditorApp::~EditorApp() {
  if (window_ == nullptr) return;
  glfwSetWindowRefreshCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

void EditorApp::StartAutosave() {
  const std::string state = io::StateFolder();
  io::Settings settings;
  if (!state.empty()) {
    const Result<io::Settings> read = io::ReadSettings(state + "/settings.json");
    if (read.ok()) {
      settings = *read;
    } else {
      std::fprintf(stderr, "marionette: warning: %s (using the defaults)\n",
                   PrintableText(read.error().message).c_str());
    }
  }
  autosave_ = std::make_unique<edit::Autosave>(edit::RecoveryFolder(state),
                                               settings.autosave_interval_seconds);
  pending_recovery_ = edit::PendingRecovery(autosave_->folder(), editor_->document().path());
  ListRecoveries();
}

void EditorApp::ListRecoveries() {
  listed_writes_ = autosave_->stats().writes;
  recoveries_ = autosave_->folder().empty() ? std::vector<edit::RecoveryEntry>()
                                            : edit::ListRecoveries(autosave_->folder());
}

void EditorApp::RunAutosave() {
  if (quit_) return;
  autosave_->Tick(*editor_, glfwGetTime());
  // The menu's list follows this document's recovery file without reading any file: each write
  // puts it first, a clean document (whose file Tick removed) drops it.
  const edit::AutosaveStats stats = autosave_->stats();
  if (stats.writes != listed_writes_ && stats.last_error.empty()) {
    DropListed(stats.last_path);
    recoveries_.insert(
        recoveries_.begin(),
        {stats.last_path,
         std::filesystem::absolute(editor_->document().path()).lexically_normal().string(),
         stats.last_written, true});
    listed_own_ = stats.last_path;
  } else if (!editor_->dirty() && !listed_own_.empty()) {
    DropListed(listed_own_);  // Tick removed the file this run wrote
    listed_own_.clear();
  }
  listed_writes_ = stats.writes;
}

void EditorApp::DropListed(const std::string& recovery_path) {
  std::erase_if(recoveries_, [&](const edit::RecoveryEntry& e) { return e.path == recovery_path; });
}

AutosaveNote EditorApp::AutosaveStatus() const {
  const edit::AutosaveStats stats = autosave_->stats();
  if (!stats.last_error.empty()) return {"Autosave failed: " + stats.last_error, true};
  if (!export_note_.empty() && export_revision_ == editor_->document().revision()) {
    return {export_note_, false};  // until the document changes
  }
  if (stats.writes == 0 || !editor_->dirty()) return {};
  const std::time_t t = std::chrono::system_clock::to_time_t(stats.last_written);
  std::tm local{};
  localtime_r(&t, &local);
  char text[32];
  std::strftime(text, sizeof(text), "autosaved %H:%M:%S", &local);
  return {text, false};
}

std::string EditorApp::OpenModal() const {
  if (pending_recovery_) return "recovery";
  if (unsaved_open_) return "unsaved-changes";
  if (!flow_.message().empty()) return "error";
  if (browser_.is_open()) return "file-browser";
  return "";
}

bool EditorApp::Frame(double elapsed_seconds) {
  const double start = glfwGetTime();
  if (glfwWindowShouldClose(window_)) {
    glfwSetWindowShouldClose(window_, GLFW_FALSE);
    flow_.RequestQuit();
  }
  editor_->AdvancePlayback(elapsed_seconds);
  BeginPlatformFrame();
  // Every key pressed since the last frame, even one pressed and released in between. While the
  // viewport's rotate runs, the keys are its own (axis letters, typed degrees, Enter, Esc).
  const std::vector<KeyPress> presses = TakeKeyPresses();
  if (OpenModal().empty() && !ImGui::GetIO().WantTextInput && !viewport_->TakesKeyboard() &&
      !breakdown_.active()) {
    for (const KeyPress& press : presses) {
      // Home over the graph editor frames its curves (graph_editor_widget.h), not the viewport.
      if (press.key == GLFW_KEY_HOME && GraphEditorHovered()) continue;
      Dispatch(ShortcutFor(press));
    }
  }
  const MenuChoice menu = DrawMenuBar(editor_.get(), &view_, recent_, recoveries_);
  show_about_ |= menu.show_about;
  Dispatch(menu.action, menu.path);
  DrawPanels();
  DrawModals();
  const FramebufferSize framebuffer = EndPlatformLayout(window_);
  // No full-window clear: the viewport clears its own area and the panels cover the rest.
  if (frame_on_first_draw_) {
    viewport_->FrameSelection(*editor_);
    frame_on_first_draw_ = false;
  }
  const render::SceneFrame scene =
      viewport_->Scene(*editor_, view_, framebuffer.scale, framebuffer.height);
  // Nothing changed on screen (nothing plays, nothing moves): nothing is drawn.
  std::string scene_bytes = SceneBytes(scene, framebuffer);
  std::string bytes = scene_bytes;
  AppendDrawDataBytes(*ImGui::GetDrawData(), &bytes);
  const bool drawn = frame_change_.Differs(std::move(bytes));
  if (drawn) {
    Present(scene, framebuffer, scene_bytes != presented_scene_);
    presented_scene_ = std::move(scene_bytes);
  }
  RunAutosave();
  SetWindowTitle(
      window_,
      "Marionette - " + BaseName(editor_->document().path()) + (editor_->dirty() ? " *" : ""),
      &title_);
  // The status bar's frame time follows frames drawn while playing or dragging (a time that
  // changed on every frame would itself change every frame, and an idle editor would never rest).
  if (drawn && (editor_->timeline().playing() || editor_->dragging())) {
    const double frame_ms = 1000 * (glfwGetTime() - start);
    smoothed_frame_ms_ =
        smoothed_frame_ms_ == 0 ? frame_ms : 0.9 * smoothed_frame_ms_ + 0.1 * frame_ms;
  }
  if (drawn) ++frames_drawn_;
  return !quit_;
}

std::string EditorApp::SceneBytes(const render::SceneFrame& scene,
                                  const FramebufferSize& framebuffer) const {
  std::string bytes;
  render::AppendSceneFrameBytes(scene, &bytes);
  // Another viewport has another mesh; a new revision may have new weights or a new rig.
  for (const uint64_t v :
       {viewport_->id(), editor_->document().revision(), static_cast<uint64_t>(framebuffer.width),
        static_cast<uint64_t>(framebuffer.height)}) {
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  return bytes;
}

std::optional<DamageRect> EditorApp::ViewDamage(const render::SceneFrame& scene,
                                                const FramebufferSize& framebuffer,
                                                bool scene_changed) {
  if (!redraw_.enabled()) return std::nullopt;
  std::string key;  // what lies under the drawn things: the camera, the area, the grid
  const auto put = [&key](const auto& value) {
    key.append(reinterpret_cast<const char*>(&value), sizeof value);
  };
  put(scene.camera.view);
  put(scene.camera.projection);
  for (const int v : {scene.x, scene.y, scene.width, scene.height, framebuffer.width,
                      framebuffer.height, scene.grid ? 1 : 0, scene.grid_image ? 1 : 0}) {
    put(v);
  }
  put(scene.background);
  put(viewport_->id());
  const std::optional<render::PixelRect> drawn =
      scene_changed ? viewport_->DrawnRect(scene) : presented_drawn_;
  std::optional<DamageRect> damage;  // nullopt: all of the view
  if (!scene_changed) {
    damage = DamageRect{};
  } else if (key == presented_view_key_ && drawn && presented_drawn_) {
    damage =
        ToDisplay(render::Union(*drawn, *presented_drawn_), framebuffer.scale, framebuffer.height);
  }
  presented_view_key_ = std::move(key);
  presented_drawn_ = drawn;
  return damage;
}

void EditorApp::Present(const render::SceneFrame& scene, const FramebufferSize& framebuffer,
                        bool scene_changed) {
  if (framebuffer.width != presented_width_ || framebuffer.height != presented_height_) {
    redraw_.Invalidate();  // a new back buffer keeps nothing
    presented_width_ = framebuffer.width;
    presented_height_ = framebuffer.height;
  }
  const render::PixelRect area{scene.x, scene.y, scene.width, scene.height};
  const PartialRedraw::Plan plan =
      redraw_.Begin(*ImGui::GetDrawData(), ViewDamage(scene, framebuffer, scene_changed),
                    ToDisplay(area, framebuffer.scale, framebuffer.height));
  if (plan.nothing()) return;  // the screen already shows it
  if (plan.whole) {
    viewport_->Draw(scene);
  } else if (plan.view) {
    const render::PixelRect within =
        ToFramebuffer(plan.view_rect, framebuffer.scale, framebuffer.height);
    viewport_->Draw(scene, &within);
  }
  DrawPlatformUi(framebuffer, plan.whole ? nullptr : &plan.ui);
  redraw_.Stamp();
  SwapPlatformBuffers(window_);
}

void EditorApp::DrawPanels() {
  const Layout layout = ComputeLayout(view_.graph_editor);
  const float middle = layout.middle_height();
  DrawOutlinerPanel(*editor_, ImVec2(0, layout.top), ImVec2(kOutlinerWidth, middle));
  DrawPropertiesPanel(*editor_, ImVec2(layout.width - kPropertiesWidth, layout.top),
                      ImVec2(kPropertiesWidth, middle));
  DrawTimelinePanel(*editor_, ImVec2(0, layout.top + middle),
                    ImVec2(layout.width, layout.timeline_height), &view_.graph_editor);
  DrawStatusBar(*editor_, *viewport_, smoothed_frame_ms_, AutosaveStatus(),
                layout.height - kStatusHeight, layout.width, kStatusHeight);
  RunBreakdown();
  viewport_->Place(kOutlinerWidth, layout.top, layout.width - kOutlinerWidth - kPropertiesWidth,
                   middle);
  if (OpenModal().empty() && !breakdown_.active()) {
    viewport_->HandleInput(*editor_, kOutlinerWidth, layout.top,
                           layout.width - kOutlinerWidth - kPropertiesWidth, middle);
  }
}

void EditorApp::RunBreakdown() {
  if (!breakdown_.active()) return;
  breakdown_.Frame(*editor_);
  if (breakdown_.active()) ImGui::SetTooltip("%s", breakdown_.Hint().c_str());
}

void EditorApp::Dispatch(Action action, const std::string& path) {
  switch (action) {
    case Action::kNone:
      return;
    case Action::kOpen:
      flow_.RequestOpen(path);
      return;
    case Action::kSave:
      flow_.RequestSave();
      return;
    case Action::kSaveAs:
      flow_.RequestSaveAs();
      return;
    case Action::kExport:
      flow_.RequestExport();
      return;
    case Action::kQuit:
      flow_.RequestQuit();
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
    case Action::kBreakdown:
      breakdown_.Start(e, ImGui::GetIO().MousePos);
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
    case Action::kToggleTextures:
      view_.textures = !view_.textures;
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
    case Action::kToggleGraphEditor:
      view_.graph_editor = !view_.graph_editor;
      break;
    default:
      break;
  }
}

FileOutcome EditorApp::Open(const std::string& path) {
  // A recovery file (File ▸ Recover Last Session) opens as the document it keeps.
  if (!autosave_->folder().empty() &&
      std::filesystem::path(path).parent_path() == autosave_->folder()) {
    return Recover(path);
  }
  const std::string previous = editor_->document().path();
  Result<edit::OpenedDocument> opened = edit::OpenDocument(path);
  if (!opened.ok()) return {false, opened.error().message};  // the open document stays
  FileOutcome outcome = Replace(std::move(opened).value(), previous);
  if (outcome.ok) recent_.Add(path);
  return outcome;
}

FileOutcome EditorApp::Recover(const std::string& recovery_path) {
  const std::string previous = editor_->document().path();
  Result<edit::RecoveredDocument> recovered = edit::OpenRecovery(recovery_path);
  if (!recovered.ok()) return {false, recovered.error().message};  // the open document stays
  FileOutcome outcome = Replace(std::move(recovered->opened), previous);
  if (outcome.ok) editor_->MarkRecovered(recovered->playhead);
  return outcome;
}

FileOutcome EditorApp::Replace(edit::OpenedDocument opened, const std::string& previous_path) {
  Result<std::unique_ptr<Viewport>> viewport = Viewport::Create(opened.document->rig());
  if (!viewport.ok()) return {false, viewport.error().message};
  // The document being closed was saved or deliberately discarded (the unsaved-changes prompt):
  // its recovery file goes, unless the new document is the same file (recovering it).
  if (opened.document->path() != previous_path) autosave_->Forget(previous_path);
  viewport_ = std::move(viewport).value();
  editor_ = std::make_unique<edit::Editor>(std::move(opened.document));
  frame_on_first_draw_ = true;
  io::RemoveStaleTemporaries(editor_->document().path());  // a save killed midway
  ListRecoveries();
  if (opened.warnings.empty()) return {};
  std::string text;
  for (const std::string& w : opened.warnings) text += w + "\n";
  return {true, "Opened with warnings:\n" + text};
}

FileOutcome EditorApp::SaveTo(const std::string& path) {
  const std::string previous = editor_->document().path();
  const Status saved = edit::SaveDocument(editor_->document(), path);
  if (!saved.ok()) return {false, saved.error().message};
  editor_->MarkSaved(path);
  recent_.Add(path);
  autosave_->Forget(previous);  // a clean save: no recovery file
  autosave_->Forget(path);
  DropListed(edit::RecoveryPath(autosave_->folder(), previous));
  DropListed(edit::RecoveryPath(autosave_->folder(), path));
  return {};
}

void EditorApp::Quit() {
  // Quitting with unsaved changes means "Don't Save" was chosen: nothing to recover. A clean
  // quit removes what this run autosaved, and leaves a recovery file that was neither recovered
  // nor discarded at start.
  if (editor_->dirty()) {
    autosave_->Forget(editor_->document().path());
  } else {
    autosave_->ForgetWritten();
  }
  quit_ = true;
}

FileOutcome EditorApp::ExportTo(const std::string& path) {
  edit::ExportReport report;
  const Status exported = edit::ExportDocument(editor_->document(), path, std::nullopt, &report);
  if (!exported.ok()) return {false, exported.error().message};
  export_note_ = "exported " + std::filesystem::path(path).filename().string() + ": " +
                 edit::DescribeExport(report);
  export_revision_ = editor_->document().revision();
  return {};
}

void EditorApp::ChoosePath(PathPurpose purpose, const std::string& folder,
                           const std::string& name) {
  browser_.Open(purpose, folder, name);
}

void EditorApp::DrawModals() {
  DrawRecoveryModal();
  DrawFileBrowser();
  DrawUnsavedChangesModal();
  DrawMessageModal();
  DrawShortcutsWindow();
  DrawAboutWindow();
}

void EditorApp::DrawFileBrowser() {
  if (std::optional<std::string> chosen = browser_.Draw(); chosen.has_value()) {
    flow_.PathChosen(*chosen);
  } else if (flow_.choosing() && !browser_.is_open()) {
    flow_.PathCancelled();
  }
}

void EditorApp::DrawRecoveryModal() {
  if (!pending_recovery_) return;
  const std::optional<RecoveryAnswer> answer =
      DrawRecoveryPrompt(*pending_recovery_, &recovery_buttons_);
  if (!answer) return;
  const edit::RecoveryEntry entry = *pending_recovery_;
  pending_recovery_.reset();
  recovery_buttons_.clear();
  if (*answer == RecoveryAnswer::kRecover) {
    const FileOutcome recovered = Recover(entry.path);
    if (!recovered.message.empty()) flow_.ShowMessage(recovered.message);
  } else if (*answer == RecoveryAnswer::kDiscard) {
    std::error_code error;
    std::filesystem::remove(entry.path, error);
    ListRecoveries();
  }
}

void EditorApp::DrawAboutWindow() {
  if (!show_about_) return;
  ImGui::Begin("About Marionette", &show_about_, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted(
      "Marionette: a desktop editor for posing and keyframing skinned characters.");
  ImGui::Text("Dear ImGui %s, OpenGL %s", IMGUI_VERSION,
              reinterpret_cast<const char*>(glGetString(GL_VERSION)));
  ImGui::End();
}

void EditorApp::DrawUnsavedChangesModal() {
  constexpr const char* kPopup = "Unsaved changes";
  if (flow_.asking_unsaved() && !ImGui::IsPopupOpen(kPopup)) ImGui::OpenPopup(kPopup);
  unsaved_open_ = ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!unsaved_open_) return;
  ImGui::Text("Save changes to %s before %s?", BaseName(editor_->document().path()).c_str(),
              flow_.pending_action());
  const bool save = ImGui::Button("Save");
  ImGui::SameLine();
  const bool discard = ImGui::Button("Don't Save");
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel") || PressedThisFrame(GLFW_KEY_ESCAPE);
  if (save || discard || cancel) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  if (save || discard || cancel) {
    unsaved_open_ = false;
    flow_.AnswerUnsaved(save      ? UnsavedAnswer::kSave
                        : discard ? UnsavedAnswer::kDiscard
                                  : UnsavedAnswer::kCancel);
  }
}

void EditorApp::DrawMessageModal() {
  constexpr const char* kPopup = "Error";
  if (!flow_.message().empty() && !ImGui::IsPopupOpen(kPopup)) ImGui::OpenPopup(kPopup);
  if (!ImGui::BeginPopupModal(kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 45);
  ImGui::TextUnformatted(PrintableText(flow_.message()).c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::Button("OK") || PressedThisFrame(GLFW_KEY_ENTER) ||
      PressedThisFrame(GLFW_KEY_ESCAPE)) {
    flow_.DismissMessage();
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

}  // namespace marionette::app
