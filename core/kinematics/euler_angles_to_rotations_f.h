// Twist-bend-twist angles to rotations in single precision, 8 bones at once: the float kernel
// beside EulerAnglesToRotation (euler_angles_to_transform.h), R = Rx(θ3) · Rz(θ2) · Rx(θ1) for
// xzx = (θ1, θ2, θ3) degrees, written into the blocks the float FK takes
// (forward_kinematics_f.h, RotationBlocksF: lane l of block b is bone 8 b + l).
//
// Sines and cosines: each angle reduced exactly (two Sterbenz subtractions) to r ∈ [−45°, 45°] by
// the nearest multiple q of 90°, then polynomials in r (radians) on [−π/4, π/4] (truncation below
// 2e-9) and the quadrant q mod 4. Exact reduction for angles up to about 5.8e7°; callers take the
// whole turns out of angles in double first (a float angle of thousands of degrees has lost its
// fraction: 1.2e-4° at 2048°).
//
// Precision: every entry within 1e-6 of EulerAnglesToRotation of the same (float) angles
// (measured 6.2e-8 over ±720°; the sines and cosines 8.1e-8, up to 5e7°).
#pragma once

#include <span>

#include "core/base/affine_f.h"
#include "core/kinematics/forward_kinematics_f.h"

namespace marionette::kinematics {

// sin and cos of 8 angles in degrees, lane by lane.
void SinCosDegrees(const Float8& degrees, Float8* sine, Float8* cosine);

// Input: xzx_degrees, #bones (θ1, θ2, θ3, ·) in degrees (lane 3 ignored).
// Output: *rotations resized to ceil(#bones / 8) blocks; lanes past the last bone the identity.
void EulerAnglesToRotationsF(std::span<const Float4> xzx_degrees, RotationBlocksF* rotations);

}  // namespace marionette::kinematics
