#include "tests/support/shared_rigs.h"

#include <algorithm>
#include <filesystem>

#include "tests/support/test_data.h"

namespace marionette::testing {
namespace {

namespace fs = std::filesystem;

// Files under SharedDataPath(folder) whose extension is one of `extensions`, recursively.
void Collect(const std::string& folder, const std::vector<std::string>& extensions,
             std::vector<std::string>* out) {
  if (!HasSharedData(folder)) return;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(SharedDataPath(folder))) {
    if (!e.is_regular_file()) continue;
    const std::string extension = e.path().extension().string();
    if (std::find(extensions.begin(), extensions.end(), extension) != extensions.end()) {
      out->push_back(e.path().string());
    }
  }
}

}  // namespace

std::vector<std::string> SharedRigFiles() {
  std::vector<std::string> files;
  Collect("seed-rigs", {".json"}, &files);
  Collect("gltf", {".gltf", ".glb"}, &files);
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace marionette::testing
