#include "core/io/read_rig_file.h"

#include <algorithm>
#include <cctype>

#include "core/io/bvh_rig.h"

namespace marionette::io {

bool IsBvhPath(const std::string& path) {
  constexpr std::string_view kExtension = ".bvh";
  if (path.size() < kExtension.size()) return false;
  return std::equal(kExtension.begin(), kExtension.end(), path.end() - 4, [](char a, char b) {
    return a == std::tolower(static_cast<unsigned char>(b));
  });
}

Result<SeedRig> ReadRigFile(const std::string& path) {
  return IsBvhPath(path) ? ReadBvhRig(path) : ReadSeedRig(path);
}

}  // namespace marionette::io
