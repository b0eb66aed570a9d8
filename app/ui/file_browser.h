// A modal ImGui file browser for Open and Save As: the folder's entries (folders first, then
// .json, .bvh, .gltf and .glb files), a path field, and OK/Cancel. Enter accepts, Esc cancels,
// double-click opens a folder or accepts a file.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace marionette::app {

class FileBrowser {
 public:
  enum class Mode { kOpen, kSaveAs, kExport };

  // Opens the modal in `folder` (the current folder when empty), `file_name` pre-filled.
  void Open(Mode mode, const std::string& folder, const std::string& file_name = "");
  bool is_open() const { return open_; }
  Mode mode() const { return mode_; }

  // Draws the modal when open; returns the chosen path on the frame it is accepted.
  std::optional<std::string> Draw();

 private:
  void ReadFolder();
  bool DrawEntries(std::string* accepted);

  bool open_ = false;
  bool just_opened_ = false;
  bool focus_name_ = false;  // give the name field the keyboard on the next frame
  Mode mode_ = Mode::kOpen;
  std::string folder_;
  char name_[512] = {};
  std::vector<std::string> folders_, files_;
  std::string error_;
};

}  // namespace marionette::app
