#include "core/io/state_folder.h"

#include <cstdlib>
#include <filesystem>

namespace marionette::io {

std::string StateFolder() {
  namespace fs = std::filesystem;
  const char* xdg = std::getenv("XDG_STATE_HOME");
  if (xdg != nullptr && fs::path(xdg).is_absolute()) return (fs::path(xdg) / "marionette").string();
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0') return "";
  return (fs::path(home) / ".local" / "state" / "marionette").string();
}

}  // namespace marionette::io
