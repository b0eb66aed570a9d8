// The breakdown slider (Blender's Shift+E "breakdowner", the tween machine): a pose between the
// keys on either side of the playhead, by a factor.
//
// For each requested bone, the previous key is the last key of its track with time < t −
// kSameKeyTime and the next key the first with time > t + kSameKeyTime: a key sitting at t is
// not a neighbour (as in Blender), so dragging the slider over an existing breakdown key blends
// its neighbours. With R_p, R_n the two keys' rotations relative to rest in the bone's canonical
// frame (angle tracks: R(xzx) of DESIGN §2; quaternion tracks: Key::rotation, normalised), the
// result is the shortest-path slerp, extrapolated outside [0, 1]:
//   R = R_p · exp(f · log(R_p⁻¹ R_n)),  q_p⁻¹ q_n taken with w ≥ 0 (the shorter way round).
// It is returned as twist-bend-twist angles: of the representations of R (both xzx solutions and
// every 360° shift of each angle, kinematics::RotationToEulerAngles), the one nearest the linear
// blend of the keys' angles a_p + f (a_n − a_p), so the result stays continuous with the keys
// (keys 350° and 370° of twist give 360° at f = 0.5, not 0°). A quaternion track's key angles for
// that blend are those of R_p nearest the bone's current angles and those of R_n nearest a_p. At
// f = 0 and f = 1 an angle track gives its key's angles exactly (the same rotation, without the
// rounding of a round trip through R).
//
// The factor does not depend on where t lies between the keys, and joint limits are not applied
// (the caller clamps if it wants to); the root translation is not blended.
#pragma once

#include <span>
#include <vector>

#include "core/animation/track.h"
#include "core/base/math_types.h"

namespace marionette::edit {

// The slider's range: 0 = the previous key's pose, 1 = the next key's, ±50 % overshoot beyond.
inline constexpr double kBreakdownMinFactor = -0.5;
inline constexpr double kBreakdownMaxFactor = 1.5;

// `factor` clamped to [kBreakdownMinFactor, kBreakdownMaxFactor].
double ClampBreakdownFactor(double factor);

// Inputs:
//   clip          the keys (seconds, xzx degrees or quaternions relative to rest).
//   bones         distinct bone indices into current_pose to blend (the selection).
//   time          the playhead, seconds.
//   factor        the slider, unitless; clamped with ClampBreakdownFactor. NaN blends nothing.
//   current_pose  #bones xzx degrees: the pose shown now (the values kept where nothing is
//                 blended, and the anchor of quaternion tracks' angles).
// Output:
//   *pose         #bones xzx degrees: current_pose with each blended bone's angles replaced. May be
//                 &current_pose.
// Returns the bones that were blended, in the order given. A bone is left as it is when it has no
// track, no previous or no next key, or its keys give no finite rotation (a zero quaternion).
std::vector<int> BreakdownPose(const animation::Clip& clip, std::span<const int> bones, double time,
                               double factor, const std::vector<Vec3>& current_pose,
                               std::vector<Vec3>* pose);

}  // namespace marionette::edit
