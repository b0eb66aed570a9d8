#include "core/io/file_kind.h"

#include <algorithm>
#include <cctype>
#include <string_view>

namespace marionette::io {
namespace {

bool EndsWithNoCase(const std::string& path, std::string_view suffix) {
  if (path.size() < suffix.size()) return false;
  return std::equal(
      suffix.begin(), suffix.end(), path.end() - static_cast<long>(suffix.size()),
      [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

}  // namespace

bool IsBvhPath(const std::string& path) { return EndsWithNoCase(path, ".bvh"); }

bool IsGltfPath(const std::string& path) {
  return EndsWithNoCase(path, ".gltf") || EndsWithNoCase(path, ".glb");
}

}  // namespace marionette::io
