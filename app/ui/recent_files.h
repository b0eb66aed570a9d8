// The recently opened or saved files, most recent first, kept across runs in
// $XDG_CONFIG_HOME/marionette/recent_files.txt (~/.config/... without XDG_CONFIG_HOME), one
// absolute path per line.
#pragma once

#include <string>
#include <vector>

namespace marionette::app {

class RecentFiles {
 public:
  static constexpr size_t kMaxFiles = 10;

  // Reads the list (empty when there is none or it cannot be read).
  static RecentFiles Load();
  // Moves `path` (made absolute) to the front and writes the list back (atomically; a failure
  // to write is ignored: the list is a convenience).
  void Add(const std::string& path);
  const std::vector<std::string>& files() const { return files_; }

 private:
  std::vector<std::string> files_;
};

}  // namespace marionette::app
