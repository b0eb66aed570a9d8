// Edits of a track's Bézier handles and interpolations that keep the curve where they promise
// to. `keys` are one angle track's keys (strictly increasing times); k a key index; channel 0, 1
// or 2 (θ1, θ2, θ3). Offsets in seconds and degrees, relative to the key (key_handles.h).
#pragma once

#include <span>

#include "core/animation/key_handles.h"
#include "core/animation/track.h"

namespace marionette::animation {

// Sets one side of key k's handle on `channel` to `type`. An aligned or free side starts from
// its current effective offset, so the curve does not move until the handle does (except that an
// aligned side facing a non-aligned one turns to oppose it); a computed side's stored offset
// becomes zero. Setting both sides aligned makes the in-side oppose the out-side.
void SetHandleType(std::span<Key> keys, size_t k, int channel, HandleSide side, HandleType type);

// Moves one side of key k's handle on `channel` to `offset` (its dt clamped to ≤ 0 for the
// in-side, ≥ 0 for the out-side). As in Blender: dragging an auto or auto-clamped side makes both
// sides aligned, a vector side becomes free; the other side, when aligned, turns to stay
// collinear (opposite), keeping its time extent.
void MoveHandle(std::span<Key> keys, size_t k, int channel, HandleSide side, HandleOffset offset);

// Sets the interpolation of the segment that starts at key k, keeping its curve wherever the
// target can represent it: Catmull-Rom to Bézier gives auto sides (the Catmull-Rom tangents),
// linear to Bézier vector sides (the same straight line), on every channel of key k's out-side
// and key k + 1's in-side; an aligned side facing a changed side is first made free, so the
// neighbouring segments keep their curves too. Bézier to Catmull-Rom or linear is exact when the
// handles are the auto or vector ones. Other conversions (to or from step) change the curve.
// Quaternion tracks are not handled here (a Bézier key needs angles).
void ConvertInterpolation(std::span<Key> keys, size_t k, Interpolation target);

// Whether the segment starting at a key of this interpolation has handles that shape it or can
// be made to (ConvertInterpolation to Bézier keeps its curve): Bézier, Catmull-Rom and linear.
bool HasShapingHandles(Interpolation interpolation);

// Every Catmull-Rom and linear segment of `keys` made Bézier with ConvertInterpolation: the same
// curve, whose handles now show the tangents it has at each key. Step segments stay.
void MakeSegmentsBezier(std::span<Key> keys);

}  // namespace marionette::animation
