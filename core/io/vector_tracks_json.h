// The bones' translation and scale tracks in the keyframe file (version 4): the optional members
// "translations" and "scales", each a list of
//   {"bone": "hips", "keys": [{"t": 0, "v": [0, 0.1, 0], "interpolation": "linear"}, ...]}
// with "in" and "out" tangents ([x, y, z] per second) on cubic-spline keys. Translations are in
// the bone's canonical frame (rest-space units), scales along the bone's scale axes
// (animation::VectorTrack). Internal to core/io. See docs/KEYFRAME_FILE.md.
#pragma once

#include <string_view>
#include <vector>

#include "core/animation/track.h"
#include "core/base/result.h"
#include "core/io/json_access.h"
#include "core/io/json_writer.h"
#include "core/rig/skeleton.h"

namespace marionette::io {

// Writes `"member": [...]` for the tracks with keys, in skeleton order; nothing when none has.
void WriteVectorTracks(std::string_view member, const std::vector<animation::VectorTrack>& tracks,
                       const rig::Skeleton& skeleton, JsonWriter* json);

// The "keys" of one track object `track`: times ≥ 0 and strictly increasing, finite values,
// interpolation "catmull-rom", "linear", "step" or "cubic-spline". Errors name the place
// ("translations[0].keys[2].t: key times must be strictly increasing (0.5 after 0.75)").
Result<std::vector<animation::VectorKey>> ReadVectorKeys(const JsonValue& track);

}  // namespace marionette::io
