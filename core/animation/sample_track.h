// Sampling a track or a whole clip at a time (seconds) -> twist-bend-twist angles (degrees).
//
// Rules (DESIGN §2): no key = rest (0); one key = constant; outside [t_0, t_n] clamp to the end
// key; inside, the segment's left key picks Catmull-Rom, linear or step. Angles are not wrapped.
#pragma once

#include <span>
#include <vector>

#include "core/animation/track.h"

namespace marionette::animation {

// The value of `track` at time t. A quaternion track's rotation at t (glTF's rules on its keys:
// step, shortest-path slerp, or cubic spline then normalised; clamped outside the keys) is
// returned as the twist-bend-twist angles of that rotation (R(xzx) equals it).
Vec3 SampleTrack(const Track& track, double t);

// A quaternion track's rotation at time t (unit); the identity for a track without keys.
Quat SampleTrackRotation(const Track& track, double t);

// As SampleTrack, with *segment_hint a segment index from a previous call (or 0): sequential
// playback then finds its segment in O(1). The hint is updated.
Vec3 SampleTrack(const Track& track, double t, size_t* segment_hint);

// Output: *xzx resized to bone_count; bones without a track get (0, 0, 0).
void SampleClip(const Clip& clip, double t, int bone_count, std::vector<Vec3>* xzx);

// The clip's root translation at time t (rest-space units): linear between its keys, the end
// key's outside them, zero without keys.
Vec3 SampleRootTranslation(const Clip& clip, double t);
// The same of root translation keys alone (strictly increasing times).
Vec3 SampleRootTranslation(std::span<const TranslationKey> keys, double t);

}  // namespace marionette::animation
