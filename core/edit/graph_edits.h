// Graph editor operations on a DocumentState: points (a key of one channel, or one of its Bézier
// handles: animation::GraphPoint) are moved, retyped and eased. Times in seconds, values in
// degrees (curve space). Like keyframe_edits.h, each keeps tracks and keys in order; callers
// make the change one undo step (Editor). Angle tracks are edited; a quaternion track is edited
// only when angle keys represent it exactly (animation::LosslessAngleTrack), and it then becomes
// that angle track; other quaternion tracks are left alone (the graph editor shows them
// read-only).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/animation/bezier_segment.h"
#include "core/animation/graph_point.h"
#include "core/animation/track.h"
#include "core/edit/document_state.h"
#include "core/edit/keyframe_edits.h"

namespace marionette::edit {

// Where `point` is in curve space: a key's (time, value) or its handle's absolute position;
// nothing when the clip has no such key or the track holds quaternions that angles cannot
// represent exactly.
std::optional<animation::CurvePoint> GraphPointPosition(const animation::Clip& clip,
                                                        const animation::GraphPoint& point);

// Puts each point at `targets[i]` (same size as `points`). A key point moves its whole key (a
// key holds all three channels at one time) to the target's time, rounded to a frame when
// snap_fps > 0 and kept ≥ 0, and sets its channel to the target's value; a moved key landing on
// a key that is not moved replaces it. A handle point becomes the offset from its key's new place
// (animation::MoveHandle: auto handles turn aligned, vector ones free); a handle whose key is
// moved too follows the key instead. Returns the points' new refs, in the order given.
std::vector<animation::GraphPoint> PlaceGraphPoints(DocumentState* state,
                                                    std::span<const animation::GraphPoint> points,
                                                    std::span<const animation::CurvePoint> targets,
                                                    double snap_fps);

// Sets the handle type of the points: both sides of a key point's channel, or one handle's side.
void SetGraphHandleType(DocumentState* state, std::span<const animation::GraphPoint> points,
                        animation::HandleType type);

// The key menu's ease presets, for the segment that starts at each key (to the next key).
enum class EasePreset {
  kEaseIn,     // starts slowly: a flat out-handle 42 % of the segment long, then straight in
  kEaseOut,    // ends slowly: straight out, a flat in-handle 42 % long at the next key
  kEaseInOut,  // both flat, 42 % long (CSS's ease-in-out, 0.42 / 0.58)
  kLinear,     // vector handles on both: a straight line
};

// Makes the segments that start at `keys` (bone and time; every channel) Bézier with the
// preset's handles: free flat sides for the eased ends, vector sides for the straight ones. A key
// without a next key has no segment and is left alone.
void ApplyEasePreset(DocumentState* state, std::span<const KeyRef> keys, EasePreset preset);

}  // namespace marionette::edit
