#include "app/ui/default_character_path.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#ifndef MARIONETTE_DEFAULT_CHARACTER
#error "the build defines MARIONETTE_DEFAULT_CHARACTER (assets/CMakeLists.txt)"
#endif

namespace marionette::app {

std::string DefaultCharacterPath() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("MARIONETTE_DEFAULT_CHARACTER"); env != nullptr && *env) {
    candidates.push_back(env);
  }
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    candidates.push_back(
        (exe.parent_path() / ".." / "assets" / "default_character" / "wave.keys.json")
            .lexically_normal()
            .string());
  }
  candidates.push_back(MARIONETTE_DEFAULT_CHARACTER);
  for (const std::string& path : candidates) {
    if (std::filesystem::is_regular_file(path, error)) return path;
  }
  return candidates.back();
}

}  // namespace marionette::app
