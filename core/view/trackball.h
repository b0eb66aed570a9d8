// Rotating a bone with the mouse: a free trackball and a rotation ring about a fixed axis.
//
// Pixels follow OrbitCamera: continuous viewport coordinates, (0, 0) at the top-left corner, y
// down. Both functions return a world-space rotation R (the rig's rest/posed space) to be applied
// on the left of a world orientation, about the caller's pivot: p' = pivot + R (p − pivot). Pass
// the drag's start as (x0, y0) and the current mouse position as (x1, y1).
#pragma once

#include "core/base/math_types.h"
#include "core/view/orbit_camera.h"

namespace marionette::view {

// Shoemake's arcball (K. Shoemake, "ARCBALL: A User Interface for Specifying Three-Dimensional
// Orientation Using a Mouse", Graphics Interface 1992) centred at pixel (cx, cy). Each mouse
// position is lifted onto a unit hemisphere facing the viewer, v = (u, √(1 − |u|²)) in camera
// axes with u = (x − cx, −(y − cy)) / radius_pixels (outside the circle, u is pulled onto its rim
// and v has no z). The rotation is the unit quaternion q = v1 v0* = (v0 · v1, v0 × v1): about
// v0 × v1 by twice the angle between v0 and v1, so a drag from the centre to the rim turns 180°
// and successive drags compose exactly (A -> B then B -> C equals A -> C). It follows the mouse:
// the side facing the viewer turns the way the cursor moves, so a horizontal drag turns about the
// camera's up axis and a vertical one about its right axis. The result is in world axes:
// Orientation() · R_camera · Orientation()ᵀ.
Mat3 TrackballRotation(double x0, double y0, double x1, double y1, double cx, double cy,
                       double radius_pixels, const OrbitCamera& camera);

// Rotation about the world axis `axis_world` (non-zero, any length) through `pivot_world` by the
// signed angle φ in (−180°, 180°] that the mouse swept around the pivot's screen position from
// (x0, y0) to (x1, y1) in a width × height viewport. The ring turns with the mouse as seen on
// screen: when the axis points towards the eye (axis · (eye − pivot) ≥ 0), a counter-clockwise
// sweep on screen is a positive (right-handed) turn about the axis; when it points away, a
// negative one. Identity when the pivot is not in front of the camera or a mouse position is on
// the pivot itself. For turns beyond half a revolution, accumulate the rotations of successive
// mouse moves.
Mat3 RingRotation(const Vec3& axis_world, const Vec3& pivot_world, double x0, double y0, double x1,
                  double y1, const OrbitCamera& camera, double width, double height);
// The signed angle of RingRotation about `axis_world`, degrees in (−180, 180]: RingRotation is
// the rotation by this angle about the normalised axis. 0 in the cases where it is the identity.
double RingSweepDegrees(const Vec3& axis_world, const Vec3& pivot_world, double x0, double y0,
                        double x1, double y1, const OrbitCamera& camera, double width,
                        double height);

}  // namespace marionette::view
