// The editor application inside its window: one open document (edit::Editor), the 3D viewport,
// the panels, the menu bar and shortcuts, file open/save with the unsaved-changes prompt, and the
// status bar. It holds no document state of its own: everything goes through the Editor.
#pragma once

#include <GLFW/glfw3.h>

#include <memory>
#include <optional>
#include <string>

#include "app/ui/app_action.h"
#include "app/ui/file_browser.h"
#include "app/ui/recent_files.h"
#include "app/ui/viewport.h"
#include "core/edit/editor.h"

namespace marionette::app {

class EditorApp {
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

 private:
  enum class Pending { kNone, kQuit, kOpen };
  EditorApp() = default;

  void Dispatch(Action action);
  void DispatchEdit(Action action);
  void DispatchTimeline(Action action);
  void DispatchView(Action action);
  void DrawMenuBar();
  void DrawModals();
  void DrawUnsavedChangesModal();
  void DrawErrorModal();
  void DrawShortcutsWindow();
  void DrawStatusBar(float y, float width, float height);
  void DrawPanels();

  void RequestQuit();
  void RequestOpen(const std::string& path);    // "" = choose with the file browser
  void ProceedToOpen(const std::string& path);  // after the unsaved-changes prompt
  void OpenFile(const std::string& path);
  bool Save();  // false when cancelled into Save As or failed
  // The document as glTF at `path` (".glb" added unless it ends in .glb or .gltf); errors in the
  // error modal.
  void Export(const std::string& path);
  bool SaveTo(const std::string& path);
  void UpdateTitle();
  void ShowError(const std::string& message);

  GLFWwindow* window_ = nullptr;
  std::unique_ptr<edit::Editor> editor_;
  std::unique_ptr<Viewport> viewport_;
  ViewOptions view_;
  FileBrowser browser_;
  RecentFiles recent_;
  Pending pending_ = Pending::kNone;
  std::string pending_path_;
  bool ask_unsaved_ = false, unsaved_open_ = false;
  std::string error_;
  bool error_open_ = false;
  bool show_shortcuts_ = false, show_about_ = false;
  bool quit_ = false;
  bool frame_on_first_draw_ = true;
  double smoothed_frame_ms_ = 0;
  std::string title_;
};

}  // namespace marionette::app
