// Where a key's Bézier handles are: the offsets that sampling and the graph editor use, computed
// from the neighbouring keys for the computed handle types (auto-clamped, auto, vector) and from
// the stored offset for aligned and free sides. Times in seconds, values in degrees, per channel
// (0, 1, 2 = θ1, θ2, θ3).
//
// For key k with neighbours k−1 and k+1, a computed side is a third of its segment long in time
// (the in-side a third of [t_{k−1}, t_k], the out-side a third of [t_k, t_{k+1}]; an end key's
// missing side takes the other side's length), along the slope
//   auto:         the Catmull-Rom tangent (CatmullRomTangent: through the neighbours, one-sided
//                 at the ends), so a Catmull-Rom segment made Bézier with auto sides keeps its
//                 curve exactly;
//   auto-clamped: the same slope through the neighbours, zero at an extremum and at the ends, and
//                 limited so neither handle leaves the values of its segment's keys (no
//                 overshoot);
// and a vector side is a third of the way to its neighbouring key (zero at an end), so two
// vector sides facing each other make the segment a straight line. An aligned side whose other
// side is not aligned keeps its stored time extent |dt| (a third of its segment when zero) and
// points opposite the other side; two aligned sides keep their stored offsets (edits keep them
// collinear: handle_edits.h).
#pragma once

#include <span>

#include "core/animation/bezier_segment.h"
#include "core/animation/track.h"

namespace marionette::animation {

enum class HandleSide { kIn, kOut };

// Whether sides of this type are computed from the keys (auto-clamped, auto, vector) rather than
// kept as stored (aligned, free).
bool IsComputedHandle(HandleType type);

// The offset of one side of key k's handle on `channel` (seconds, degrees), as described above.
HandleOffset EffectiveHandle(std::span<const Key> keys, size_t k, int channel, HandleSide side);

// The absolute in- and out-handle points of key k on `channel`.
struct HandlePoints {
  CurvePoint in;
  CurvePoint out;
};
HandlePoints KeyHandlePoints(std::span<const Key> keys, size_t k, int channel);

// The Bézier segment of `channel` between keys k and k + 1 (k + 1 < #keys): key k, its
// out-handle, key k + 1's in-handle, key k + 1; MonotoneInTime, so it can be sampled.
BezierSegment ChannelSegment(std::span<const Key> keys, size_t k, int channel);

}  // namespace marionette::animation
