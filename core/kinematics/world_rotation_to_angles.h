// Turning a bone about its joint by a rotation given in world (posed) space, as new
// twist-bend-twist angles (DESIGN §2).
#pragma once

#include "core/base/math_types.h"

namespace marionette::kinematics {

// The xzx degrees of the bone after the world rotation `world` about its joint, from `angles`:
// with F the rotation part of T_parent · rest_T (the frame the bone's channels act in, posed
// space; ChannelFrame's linear part), the local rotation becomes R' = Fᵀ · world · F · R(angles),
// returned as the angles nearest `reference` (so that turns beyond 180° are not wrapped).
Vec3 AnglesAfterWorldRotation(const Mat3& parent_frame, const Vec3& angles, const Mat3& world,
                              const Vec3& reference);

}  // namespace marionette::kinematics
