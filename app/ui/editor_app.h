// The editor application inside its window: one open document (edit::Editor), the 3D viewport,
// the panels, and the shell around them: the menu bar (menu_bar.h), the file flow with its
// unsaved-changes prompt (file_flow.h), the status bar (status_bar.h) and the platform glue
// (platform_frame.h). It holds no document state of its own: everything goes through the
// Editor, and every file operation through the FileFlow.
#pragma once

#include <GLFW/glfw3.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/tools/breakdown_tool.h"
#include "app/ui/app_action.h"
#include "app/ui/file_browser.h"
#include "app/ui/file_flow.h"
#include "app/ui/frame_change.h"
#include "app/ui/partial_redraw.h"
#include "app/ui/platform_frame.h"
#include "app/ui/recent_files.h"
#include "app/ui/recovery_prompt.h"
#include "app/ui/status_bar.h"
#include "app/ui/viewport.h"
#include "core/edit/autosave.h"
#include "core/edit/editor.h"
#include "core/edit/open_document.h"
#include "core/edit/recovery_store.h"

namespace marionette::app {

class EditorApp : private FileFlowHost {
 public:
  // `window` has a current GL context with ImGui initialised on it. Errors when the renderer
  // cannot be built.
  static Result<std::unique_ptr<EditorApp>> Create(GLFWwindow* window,
                                                   std::unique_ptr<edit::Document> document);
  // Detaches from the window's callbacks (the window may outlive the app).
  ~EditorApp() override;
  EditorApp(const EditorApp&) = delete;
  EditorApp& operator=(const EditorApp&) = delete;

  // One frame (events already polled): builds the UI, runs the tools, draws, presents. Returns
  // false once the application has decided to exit.
  bool Frame(double elapsed_seconds);

  const edit::Editor& editor() const { return *editor_; }
  edit::Editor& editor() { return *editor_; }
  Viewport& viewport() { return *viewport_; }
  // The modal open now ("recovery", "unsaved-changes", "error", "file-browser"), or "".
  std::string OpenModal() const;
  const edit::Autosave& autosave() const { return *autosave_; }
  // While the recovery modal is open: the recovery file it offers and its buttons' centres.
  const std::optional<edit::RecoveryEntry>& pending_recovery() const { return pending_recovery_; }
  const std::map<std::string, ImVec2>& recovery_buttons() const { return recovery_buttons_; }
  const ViewOptions& view() const { return view_; }
  const BreakdownTool& breakdown() const { return breakdown_; }
  // Frames drawn and presented since the start (a frame that would draw what is on screen is
  // not: FrameChange).
  long frames_drawn() const { return frames_drawn_; }
  // Frames drawn only in part (partial_redraw.h).
  long frames_partial() const { return redraw_.partial_frames(); }

 private:
  EditorApp() : flow_(this) {}

  void Dispatch(Action action, const std::string& path = "");
  void DispatchEdit(Action action);
  void DispatchTimeline(Action action);
  void DispatchView(Action action);
  void DrawPanels();
  void DrawModals();
  void DrawFileBrowser();
  void DrawUnsavedChangesModal();
  void DrawRecoveryModal();
  // Autosave's state folder and settings (settings.json; problems go to standard error), and the
  // recovery offered at start.
  void StartAutosave();
  void RunAutosave();
  void ListRecoveries();  // reads every recovery file: at start and when the document changes
  void DropListed(const std::string& recovery_path);
  AutosaveNote AutosaveStatus() const;
  // Replaces the document and its viewport.
  FileOutcome Replace(edit::OpenedDocument opened, const std::string& previous_path);
  FileOutcome Recover(const std::string& recovery_path);
  void DrawMessageModal();
  void DrawShortcutsWindow();
  void DrawAboutWindow();
  void RunBreakdown();
  // What this frame's 3D view draws, as bytes: the scene, the viewport, the document's revision
  // and the framebuffer's size (with the UI's draw data, frame_change_'s bytes).
  std::string SceneBytes(const render::SceneFrame& scene, const FramebufferSize& framebuffer) const;
  // The part of the 3D view whose pixels this frame's scene changes (display coordinates; empty
  // when the scene is the presented one; nullopt: all of it): where the presented and this frame's
  // drawn things lie (Viewport::DrawnRect), when what lies under them (camera, area, grid) is the
  // same. Remembers this frame's as the presented one.
  std::optional<DamageRect> ViewDamage(const render::SceneFrame& scene,
                                       const FramebufferSize& framebuffer, bool scene_changed);
  // Draws the frame (what redraw_ plans of it) and swaps the buffers.
  void Present(const render::SceneFrame& scene, const FramebufferSize& framebuffer,
               bool scene_changed);

  // FileFlowHost: what the file flow does to the document and the window.
  bool Dirty() const override { return editor_->dirty(); }
  std::string DocumentPath() const override { return editor_->document().path(); }
  FileOutcome Open(const std::string& path) override;
  FileOutcome SaveTo(const std::string& path) override;
  FileOutcome ExportTo(const std::string& path) override;
  void ChoosePath(PathPurpose purpose, const std::string& folder, const std::string& name) override;
  void Quit() override;

  GLFWwindow* window_ = nullptr;
  std::unique_ptr<edit::Editor> editor_;
  std::unique_ptr<Viewport> viewport_;
  ViewOptions view_;
  FileBrowser browser_;
  RecentFiles recent_;
  FileFlow flow_;
  BreakdownTool breakdown_;
  std::unique_ptr<edit::Autosave> autosave_;
  std::optional<edit::RecoveryEntry> pending_recovery_;  // the start's recovery modal, while open
  std::map<std::string, ImVec2> recovery_buttons_;
  std::vector<edit::RecoveryEntry> recoveries_;  // File ▸ Recover Last Session
  int listed_writes_ = -1;                       // autosave's writes when recoveries_ was listed
  std::string listed_own_;     // the recovery file this run wrote and listed ("" = none)
  bool unsaved_open_ = false;  // the prompt's popup is up
  bool show_shortcuts_ = false, show_about_ = false;
  bool quit_ = false;
  // The last export's report for the status bar, shown while the document is at its revision.
  std::string export_note_;
  uint64_t export_revision_ = 0;
  bool frame_on_first_draw_ = true;
  double smoothed_frame_ms_ = 0;
  FrameChange frame_change_;        // skips frames that would draw what is on screen
  PartialRedraw redraw_{false};     // redraws only what changed, on a software rasteriser
  std::string presented_scene_;     // SceneBytes of the presented frame
  std::string presented_view_key_;  // ViewDamage's: what lay under its drawn things
  std::optional<render::PixelRect> presented_drawn_;  // where its drawn things lay
  int presented_width_ = 0, presented_height_ = 0;    // its framebuffer
  long frames_drawn_ = 0;
  std::string title_;
};

}  // namespace marionette::app
