#include "core/io/rig_file.h"

#include <charconv>

#include "core/base/error_location.h"

namespace marionette::io {

std::string_view RigFileKindName(RigFileKind kind) {
  switch (kind) {
    case RigFileKind::kSeedRig:
      return "seed rig";
    case RigFileKind::kBvhMotion:
      return "BVH motion";
    case RigFileKind::kGltf:
      return "glTF rig";
    case RigFileKind::kFbx:
      return "FBX rig";
    case RigFileKind::kKeyframeFile:
      return "keyframe file";
  }
  return "rig";
}

Result<int> ChooseByIndexOrName(std::string_view what, const std::string& choice,
                                const std::vector<std::string>& names, std::string_view file) {
  const int count = static_cast<int>(names.size());
  if (choice.empty() && count > 0) return 0;
  int index = -1;
  const char* end = choice.data() + choice.size();
  if (std::from_chars(choice.data(), end, index).ptr == end && index >= 0 && index < count) {
    return index;
  }
  for (int i = 0; i < count; ++i) {
    if (names[static_cast<size_t>(i)] == choice) return i;
  }
  std::string list;
  for (int i = 0; i < count; ++i) {
    list += (i ? ", " : "") + std::to_string(i) + " \"" + names[static_cast<size_t>(i)] + "\"";
  }
  return MakeError(file, "",
                   "no " + std::string(what) + " \"" + choice +
                       "\" (the file has: " + (count ? list : "none") + ")");
}

}  // namespace marionette::io
