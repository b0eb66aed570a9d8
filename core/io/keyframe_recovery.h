// The "recovery" member of a keyframe file, which only recovery files (autosave) have: the
// document they keep and what of its state a keyframe file does not hold. Other readers ignore
// it, as they ignore every unknown member (docs/KEYFRAME_FILE.md):
//   "recovery": {"document": "/abs/walk.keys.json", "clip": "walk", "playhead": 1.25,
//                "pose": [[θ1, θ2, θ3], ...]}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/base/math_types.h"
#include "core/base/result.h"
#include "core/io/json_access.h"
#include "core/io/json_writer.h"

namespace marionette::io {

struct KeyframeRecovery {
  std::string document;    // the document's file (absolute): where a recovered save goes
  std::string clip;        // the clip's name (a keyframe file's is its file name's stem)
  double playhead = 0.0;   // seconds
  std::vector<Vec3> pose;  // the unkeyed pose edit, #bones xzx degrees; empty when none
};

// Writes `"recovery": {...}` as the next member of the open object.
void WriteKeyframeRecovery(const KeyframeRecovery& recovery, JsonWriter* json);

// The member of `root` (a keyframe file's top level), or nullopt when it has none. Errors name
// the JSON path ("recovery.pose[2][1]: not a number"); a pose must have `bone_count` entries.
Result<std::optional<KeyframeRecovery>> ReadKeyframeRecovery(const JsonValue& root, int bone_count);

}  // namespace marionette::io
