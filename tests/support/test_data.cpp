#include "tests/support/test_data.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>

namespace marionette::testing {

std::string SharedDataPath(const std::string& relative) {
  std::filesystem::path root(MARIONETTE_SHARED_DATA);
  if (const char* env = std::getenv("MARIONETTE_SHARED_DATA")) root = env;
  return (root / relative).lexically_normal().string();
}

bool HasSharedData(const std::string& relative) {
  std::error_code ec;
  return std::filesystem::exists(SharedDataPath(relative), ec);
}

std::string MakeTempDir(const std::string& prefix) {
  static std::atomic<int> counter{0};
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("marionette-" + prefix + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace marionette::testing
