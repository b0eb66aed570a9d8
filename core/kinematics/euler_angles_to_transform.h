// Twist-bend-twist Euler angles (DESIGN §2, the lecture's convention).
//
// xzx = (θ1, θ2, θ3) in degrees; R = Rx(θ3) · Rz(θ2) · Rx(θ1), θ1 applied first. The rotation
// acts in the bone's canonical frame (x along the bone).
#pragma once

#include "core/base/math_types.h"

namespace marionette::kinematics {

// Rotation by `degrees` about the x axis (right-handed, counter-clockwise looking down −x).
Mat3 RotationX(double degrees);
// Rotation by `degrees` about the z axis.
Mat3 RotationZ(double degrees);

// R = Rx(θ3) · Rz(θ2) · Rx(θ1) for xzx = (θ1, θ2, θ3) degrees.
Mat3 EulerAnglesToRotation(const Vec3& xzx_degrees);

// The same rotation as an affine transform with zero translation.
Affine EulerAnglesToTransform(const Vec3& xzx_degrees);

}  // namespace marionette::kinematics
