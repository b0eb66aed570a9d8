// Opens any INPUT the verbs accept (DESIGN §5) as a rig plus its animation.
#pragma once

#include <string>
#include <vector>

#include "core/animation/track.h"
#include "core/base/result.h"
#include "core/rig/rig.h"

namespace marionette::cli {

struct LoadedInput {
  std::string path;
  std::string kind;  // "seed rig"
  rig::Rig rig;
  animation::Clip clip;               // the file's animation (may have no tracks)
  std::vector<int> ik_handle_bones;   // default IK handles
  std::vector<std::string> warnings;  // printed to stderr by the verbs
};

// Reads `path` by its extension: a seed rig `.json`. Other kinds give an error naming the file.
Result<LoadedInput> LoadInput(const std::string& path);

}  // namespace marionette::cli
