// A key's Bézier handles in the keyframe file (version 3): the optional "handles" member of an
// angle track's key, one object per channel θ1, θ2, θ3:
//   "handles": [{"type": ["auto-clamped", "auto-clamped"]},
//               {"type": ["free", "aligned"], "in": [-0.2, 3.5], "out": [0.1, -1.75]},
//               {"type": ["vector", "vector"]}]
// "type" gives the in- and out-side's handle types; "in" and "out" ([dt seconds, dv degrees]
// from the key) are present exactly for aligned and free sides, in-dt ≤ 0 and out-dt ≥ 0.
// Written only when a channel differs from the default (both sides auto-clamped). Internal to
// core/io. See docs/KEYFRAME_FILE.md.
#pragma once

#include "core/animation/track.h"
#include "core/base/result.h"
#include "core/io/json_access.h"
#include "core/io/json_writer.h"

namespace marionette::io {

// Whether `key` has handles to write (a channel that is not the default).
bool HasKeyHandles(const animation::Key& key);

// Writes `"handles": [...]` as above (the caller checked HasKeyHandles).
void WriteKeyHandles(const animation::Key& key, JsonWriter* json);

// Reads the optional "handles" member of the key object `value` into key->handles (left at the
// default when absent). Errors name the place ("tracks[0].keys[1].handles[2].in[0]: an in-handle
// points back in time: dt must be ≤ 0 (got 0.5)").
Status ReadKeyHandles(const JsonValue& value, animation::Key* key);

}  // namespace marionette::io
