#include "app/ui/file_flow.h"

#include <filesystem>

#include "core/io/keyframe_file.h"

namespace marionette::app {

namespace fs = std::filesystem;

std::string SuggestedKeyframePath(const std::string& path) {
  if (io::IsKeyframeFile(path)) return path;
  const fs::path file(path);
  return (file.parent_path() / (file.stem().string() + ".keys.json")).string();
}

const char* FileFlow::pending_action() const {
  return intent_ == Intent::kQuit ? "quitting" : "opening another file";
}

void FileFlow::Show(const FileOutcome& outcome) {
  if (!outcome.message.empty()) message_ = outcome.message;
}

void FileFlow::Choose(PathPurpose purpose, const std::string& folder, const std::string& name) {
  choosing_ = purpose;
  host_->ChoosePath(purpose, folder, name);
}

void FileFlow::RequestOpen(const std::string& path) {
  open_path_ = path;
  if (host_->Dirty()) {
    intent_ = Intent::kOpen;
    asking_ = true;
    return;
  }
  ProceedToOpen();
}

void FileFlow::RequestQuit() {
  if (host_->Dirty()) {
    intent_ = Intent::kQuit;
    asking_ = true;
    return;
  }
  host_->Quit();
}

void FileFlow::RequestSave() { Save(); }

void FileFlow::RequestSaveAs() {
  const fs::path suggested = SuggestedKeyframePath(host_->DocumentPath());
  Choose(PathPurpose::kSaveAs, suggested.parent_path().string(), suggested.filename().string());
}

void FileFlow::RequestExport() {
  const fs::path suggested = SuggestedKeyframePath(host_->DocumentPath());
  const std::string name = suggested.filename().string();
  Choose(PathPurpose::kExport, suggested.parent_path().string(),
         name.substr(0, name.find('.')) + ".glb");
}

bool FileFlow::Save() {
  const std::string path = host_->DocumentPath();
  if (!io::IsKeyframeFile(path)) {
    RequestSaveAs();
    return false;
  }
  const FileOutcome saved = host_->SaveTo(path);
  Show(saved);
  return saved.ok;
}

void FileFlow::AnswerUnsaved(UnsavedAnswer answer) {
  asking_ = false;
  if (answer == UnsavedAnswer::kCancel) {
    intent_ = Intent::kNone;
  } else if (answer == UnsavedAnswer::kDiscard || Save()) {
    Continue();
  } else if (!choosing_) {
    intent_ = Intent::kNone;  // the save failed: stay, with the document as it is
  }                           // else Save As is choosing a path: PathChosen goes on
}

void FileFlow::Continue() {
  const Intent intent = intent_;
  intent_ = Intent::kNone;
  if (intent == Intent::kQuit) host_->Quit();
  if (intent == Intent::kOpen) ProceedToOpen();
}

void FileFlow::ProceedToOpen() {
  if (open_path_.empty()) {
    Choose(PathPurpose::kOpen, fs::path(host_->DocumentPath()).parent_path().string(), "");
    return;
  }
  Show(host_->Open(open_path_));
}

void FileFlow::PathChosen(const std::string& path) {
  const std::optional<PathPurpose> purpose = choosing_;
  choosing_.reset();
  if (purpose == PathPurpose::kOpen) {
    Show(host_->Open(path));
  } else if (purpose == PathPurpose::kExport) {
    const bool gltf = path.ends_with(".glb") || path.ends_with(".gltf");
    Show(host_->ExportTo(gltf ? path : path + ".glb"));
  } else if (purpose == PathPurpose::kSaveAs) {
    const FileOutcome saved = host_->SaveTo(path);
    Show(saved);
    if (saved.ok) {
      Continue();
    } else {
      intent_ = Intent::kNone;
    }
  }
}

void FileFlow::PathCancelled() {
  choosing_.reset();
  intent_ = Intent::kNone;
}

}  // namespace marionette::app
