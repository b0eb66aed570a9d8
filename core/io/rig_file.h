// What a file that opens as a rig holds: the rig, its animation, its IK handle set-up and its
// frame range, whichever reader made it (seed rig, BVH, glTF, keyframe file).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/animation/time_range.h"
#include "core/animation/track.h"
#include "core/base/result.h"
#include "core/rig/ik_handle_setup.h"
#include "core/rig/rig.h"

namespace marionette::io {

enum class RigFileKind { kSeedRig, kBvhMotion, kGltf, kKeyframeFile, kFbx };

// "seed rig", "BVH motion", "glTF rig", "keyframe file" or "FBX rig", as `marionette info` names
// them.
std::string_view RigFileKindName(RigFileKind kind);

// Which skin and clip a file opens with, each by index ("1") or by name ("Walk"); "" = the first.
// Files with one skin and clip (seed rigs, BVH) take "", "0" or its name.
struct RigFileChoice {
  std::string clip;
  std::string skin;
};

// The index in `names` that `choice` picks (an index, else a name; "" = 0). Errors name `file`
// and list what it has: `Fox.glb: no clip "Jump" (the file has: 0 "Survey", 1 "Walk", 2 "Run")`.
Result<int> ChooseByIndexOrName(std::string_view what, const std::string& choice,
                                const std::vector<std::string>& names, std::string_view file);

struct RigFile {
  std::string path;  // the file opened, as given
  RigFileKind kind = RigFileKind::kSeedRig;
  // The file the rig itself came from: `path`, or for a keyframe file the rig it names (resolved
  // against the keyframe file's folder).
  std::string rig_path;
  rig::Rig rig;          // skeleton, mesh, weights (weights may be empty)
  animation::Clip clip;  // the file's animation, tracks by skeleton index (may have none)
  // Every clip of the file in its order (glTF animations; the one clip of other kinds), `clip`
  // being a copy of clips[clip_index] as opened (a keyframe file's keys replace both).
  std::vector<animation::Clip> clips;
  int clip_index = 0;
  // A keyframe file's: the clips of the rig file it names as that file has them (before its keys).
  std::vector<animation::Clip> rig_clips;
  // The skin the rig was made of: its index in the file (glTF; 0 otherwise) and name.
  int skin_index = 0;
  std::string skin_name;
  // The IK handle set-up: a seed rig's ik_constraints (chains to the root, not pinned), a keyframe
  // file's handles; skeleton indices.
  std::vector<rig::IkHandleSetup> ik_handles;
  std::vector<std::string> warnings;  // one line each, naming the file (e.g. a missing weight file)
  // The file's own frame rate and frame range (BVH motion, keyframe files); nothing for seed rigs
  // and glTF, which are opened at 24 fps up to their last key.
  std::optional<animation::TimeRange> range;
};

}  // namespace marionette::io
