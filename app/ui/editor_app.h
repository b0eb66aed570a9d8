// The editor application inside its window: one open document (edit::Editor), the 3D viewport,
// the panels, and the shell around them: the menu bar (menu_bar.h), the file flow with its
// unsaved-changes prompt (file_flow.h), the status bar (status_bar.h) and the platform glue
// (platform_frame.h). It holds no document state of its own: everything goes through the
// Editor, and every file operation through the FileFlow.
#pragma once

#include <GLFW/glfw3.h>

#include <memory>
#include <optional>
#include <string>

#include "app/tools/breakdown_tool.h"
#include "app/ui/app_action.h"
#include "app/ui/file_browser.h"
#include "app/ui/file_flow.h"
#include "app/ui/recent_files.h"
#include "app/ui/viewport.h"
#include "core/edit/editor.h"

namespace marionette::app {

class EditorApp : private FileFlowHost {
 public:
  // `window` has a current GL context with ImGui initialised on it. Errors when the renderer
  // cannot be built.
  static Result<std::unique_ptr<EditorApp>> Create(GLFWwindow* window,
                                                   std::unique_ptr<edit::Document> document);

  // One frame (events already polled): builds the UI, runs the tools, draws, presents. Returns
  // false once the application has decided to exit.
  bool Frame(double elapsed_seconds);

  const edit::Editor& editor() const { return *editor_; }
  edit::Editor& editor() { return *editor_; }
  Viewport& viewport() { return *viewport_; }
  // The modal open now ("unsaved-changes", "error", "file-browser"), or "".
  std::string OpenModal() const;
  const ViewOptions& view() const { return view_; }
  const BreakdownTool& breakdown() const { return breakdown_; }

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
  void DrawMessageModal();
  void DrawShortcutsWindow();
  void DrawAboutWindow();
  void RunBreakdown();

  // FileFlowHost: what the file flow does to the document and the window.
  bool Dirty() const override { return editor_->dirty(); }
  std::string DocumentPath() const override { return editor_->document().path(); }
  FileOutcome Open(const std::string& path) override;
  FileOutcome SaveTo(const std::string& path) override;
  FileOutcome ExportTo(const std::string& path) override;
  void ChoosePath(PathPurpose purpose, const std::string& folder, const std::string& name) override;
  void Quit() override { quit_ = true; }

  GLFWwindow* window_ = nullptr;
  std::unique_ptr<edit::Editor> editor_;
  std::unique_ptr<Viewport> viewport_;
  ViewOptions view_;
  FileBrowser browser_;
  RecentFiles recent_;
  FileFlow flow_;
  BreakdownTool breakdown_;
  bool unsaved_open_ = false;  // the prompt's popup is up
  bool show_shortcuts_ = false, show_about_ = false;
  bool quit_ = false;
  bool frame_on_first_draw_ = true;
  double smoothed_frame_ms_ = 0;
  std::string title_;
};

}  // namespace marionette::app
