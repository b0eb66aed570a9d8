#include "app/ui/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/io/write_file_atomic.h"

namespace marionette::app {
namespace {

std::filesystem::path ListPath() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  std::filesystem::path base = xdg != nullptr && *xdg ? std::filesystem::path(xdg)
                               : home != nullptr      ? std::filesystem::path(home) / ".config"
                                                      : std::filesystem::path(".");
  return base / "marionette" / "recent_files.txt";
}

}  // namespace

RecentFiles RecentFiles::Load() {
  RecentFiles recent;
  std::ifstream in(ListPath());
  std::string line;
  while (std::getline(in, line) && recent.files_.size() < kMaxFiles) {
    if (!line.empty()) recent.files_.push_back(line);
  }
  return recent;
}

void RecentFiles::Add(const std::string& path) {
  std::error_code error;
  const std::string absolute = std::filesystem::absolute(path, error).lexically_normal().string();
  files_.erase(std::remove(files_.begin(), files_.end(), absolute), files_.end());
  files_.insert(files_.begin(), absolute);
  if (files_.size() > kMaxFiles) files_.resize(kMaxFiles);
  const std::filesystem::path list = ListPath();
  std::filesystem::create_directories(list.parent_path(), error);
  std::string text;
  for (const std::string& file : files_) text += file + "\n";
  (void)io::WriteFileAtomic(list.string(), text);
}

}  // namespace marionette::app
