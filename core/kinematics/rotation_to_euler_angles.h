// The inverse of EulerAnglesToRotation: twist-bend-twist angles of a rotation (DESIGN §2).
#pragma once

#include "core/base/math_types.h"

namespace marionette::kinematics {

// xzx = (θ1, θ2, θ3) degrees with Rx(θ3) Rz(θ2) Rx(θ1) = rotation. Of the two solutions
// (θ1, θ2, θ3) and (θ1 ± 180, −θ2, θ3 ± 180), and of every 360° shift of each angle, returns the
// one nearest to `reference` (sum of squared differences). When θ2 is 0 or ±180 only θ1 + θ3 (or
// θ3 − θ1) is determined; the twist is then split as near `reference` as possible.
Vec3 RotationToEulerAngles(const Mat3& rotation, const Vec3& reference = Vec3::Zero());

}  // namespace marionette::kinematics
