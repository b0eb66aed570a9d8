// Opens any INPUT the verbs accept (DESIGN §5) as a rig plus its animation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/animation/time_range.h"
#include "core/animation/track.h"
#include "core/base/result.h"
#include "core/rig/ik_handle_setup.h"
#include "core/rig/rig.h"

namespace marionette::cli {

struct LoadedInput {
  std::string path;
  std::string kind;  // "seed rig", "BVH motion" or "keyframe file"
  rig::Rig rig;
  animation::Clip clip;                        // the file's animation (may have no tracks)
  std::vector<rig::IkHandleSetup> ik_handles;  // the IK handle set-up (seed rigs: chains to
                                               // the root, not pinned)
  std::vector<std::string> warnings;           // printed to stderr by the verbs
  std::optional<animation::TimeRange> range;   // the file's frame rate and range (BVH), if any
};

// Reads `path` by its kind: a keyframe file (a name ending in ".keys.json", or a ".json" whose
// "format" is "marionette-keys") as LoadKeyframeInput does; another ".json" as a seed rig; a
// ".bvh" as BVH motion (io::BvhRig); a ".gltf" or ".glb" as its first skin's rig and first
// animation (gltf::GltfRig). Other kinds give an error naming the file.
Result<LoadedInput> LoadInput(const std::string& path);

// Reads the keyframe file at `path` and the rig it names (rig.path, relative to the file): the
// rig with the file's keys as its clip and the file's IK handles. path = `path`, kind = "keyframe
// file"; the rig's warnings and those of matching bones by name are in `warnings`. The rig must
// not be another keyframe file.
Result<LoadedInput> LoadKeyframeInput(const std::string& path);

// Reads the keyframe file at `path` against input->rig's skeleton (bones matched by name; a
// fingerprint that differs gives warnings): its keys replace input->clip, its IK handles
// input->ik_handles, its warnings are appended. On error *input is unchanged.
Status ApplyKeyframeFile(const std::string& path, LoadedInput* input);

}  // namespace marionette::cli
