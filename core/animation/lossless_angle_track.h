// A quaternion track (imported from glTF) as twist-bend-twist angle keys, where that loses
// nothing: the graph editor shows and edits such a track as angles, and others read-only.
#pragma once

#include <optional>

#include "core/animation/track.h"

namespace marionette::animation {

// The angle track whose rotation equals quaternion track `track`'s at every time, or nothing
// when the angle interpolations cannot represent it. Keys keep their times; each key's angles
// are its rotation's, chosen nearest the previous key's (kinematics::RotationToEulerAngles), so
// the curves are continuous. Step keys become step keys and slerp (linear) keys linear ones;
// slerp equals a linear blend of the angles only when at most one angle changes over the segment
// (a rotation about a fixed axis). Checked, not assumed: both tracks are sampled at the keys and
// 16 times inside each segment and must agree within 1e-9 (rotation matrix entries). Cubic-spline
// keys are never lossless. An angle track is returned as it is.
std::optional<Track> LosslessAngleTrack(const Track& track);

}  // namespace marionette::animation
