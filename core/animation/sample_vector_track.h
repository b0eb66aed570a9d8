// Sampling a bone's translation or scale track (animation::VectorTrack) at a time (seconds).
//
// Rules: outside [t_0, t_n] the end key's value; inside, the segment's left key picks step,
// linear, glTF's cubic spline (Hermite on the keys' tangents scaled by the key interval), or
// Catmull-Rom on each component (DESIGN §2's tangents; kBezier samples as Catmull-Rom).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/animation/track.h"

namespace marionette::animation {

// The value of `keys` (strictly increasing times, at least one) at time t.
Vec3 SampleVectorKeys(std::span<const VectorKey> keys, double t);

// The same curve as keys that all use glTF's cubic spline (kCubicSpline): each segment's tangents
// are what it samples with (Catmull-Rom's, a linear segment's slope at both ends, a cubic
// spline's own), so SampleVectorKeys gives the same values at every time (to rounding). nullopt
// for no keys, or when a segment other than the last key's steps, which a cubic cannot hold.
std::optional<std::vector<VectorKey>> AsCubicSplineKeys(std::span<const VectorKey> keys);

// The clip's bone translations at t into *translations: #bones entries (zero for a bone without
// a translation track), or empty when the clip has no translation track.
void SampleClipTranslations(const Clip& clip, double t, int bone_count,
                            std::vector<Vec3>* translations);
// The same of the scales (one for a bone without a scale track; empty without scale tracks).
void SampleClipScales(const Clip& clip, double t, int bone_count, std::vector<Vec3>* scales);

}  // namespace marionette::animation
