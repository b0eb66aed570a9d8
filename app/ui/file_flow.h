// The editor's file flow as one small state machine: open, save, save as, export and quit, with
// the unsaved-changes prompt before quit and open. It draws nothing and calls no GUI: the shell
// shows the prompt while asking_unsaved(), opens the file browser when the host is told to
// choose a path, and reports the answers back. Nothing is lost on the way: quit and open wait
// for the prompt, a cancelled or failed save cancels what it was for, and a failed open leaves
// the open document as it was (the host's Open).
#pragma once

#include <optional>
#include <string>

#include "app/ui/file_browser.h"

namespace marionette::app {

using PathPurpose = FileBrowser::Mode;  // what a chosen path is for: open, save as or export

enum class UnsavedAnswer { kSave, kDiscard, kCancel };

// What a file operation did: ok, and a message to show (an error, or an open's warnings).
struct FileOutcome {
  bool ok = true;
  std::string message;
};

// The editor side of the flow (the document and the window), which the flow drives.
class FileFlowHost {
 public:
  virtual ~FileFlowHost() = default;
  virtual bool Dirty() const = 0;
  virtual std::string DocumentPath() const = 0;
  virtual FileOutcome Open(const std::string& path) = 0;
  virtual FileOutcome SaveTo(const std::string& path) = 0;
  virtual FileOutcome ExportTo(const std::string& path) = 0;  // .glb or .gltf
  // Let the user choose a path for `purpose`, starting in `folder` with `name` filled in; the
  // answer comes back through PathChosen or PathCancelled.
  virtual void ChoosePath(PathPurpose purpose, const std::string& folder,
                          const std::string& name) = 0;
  virtual void Quit() = 0;
};

class FileFlow {
 public:
  explicit FileFlow(FileFlowHost* host) : host_(host) {}

  // The requests (menu items and shortcuts).
  void RequestOpen(const std::string& path);  // "" = choose a file
  void RequestSave();  // to the keyframe file the document came from, else as Save As
  void RequestSaveAs();
  void RequestExport();
  void RequestQuit();

  // The answers the shell reports.
  void AnswerUnsaved(UnsavedAnswer answer);
  void PathChosen(const std::string& path);
  void PathCancelled();
  void DismissMessage() { message_.clear(); }
  // A message from elsewhere (a settings file that could not be read, a recovery that failed).
  void ShowMessage(const std::string& message) { message_ = message; }

  // What the shell shows.
  bool asking_unsaved() const { return asking_; }
  // "quitting" or "opening another file": what the prompt asks to save before.
  const char* pending_action() const;
  std::optional<PathPurpose> choosing() const { return choosing_; }
  const std::string& message() const { return message_; }  // "" = none

 private:
  enum class Intent { kNone, kQuit, kOpen };

  bool Save();  // true when saved; false when it went on to Save As or failed
  void Continue();
  void ProceedToOpen();
  void Show(const FileOutcome& outcome);
  void Choose(PathPurpose purpose, const std::string& folder, const std::string& name);

  FileFlowHost* host_;
  Intent intent_ = Intent::kNone;
  std::string open_path_;  // the file to open once the prompt is answered ("" = choose one)
  bool asking_ = false;
  std::optional<PathPurpose> choosing_;
  std::string message_;
};

// Where Save As starts for a document from `path`: the keyframe file itself, else
// <folder>/<stem>.keys.json beside the rig.
std::string SuggestedKeyframePath(const std::string& path);

}  // namespace marionette::app
