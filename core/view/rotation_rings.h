// The rotation gizmo of the active bone: one ring (circle) per local axis about its joint, of a
// constant size on screen, and which ring the mouse is on.
//
// Positions are world space (the rig's posed space, metres). Pixels follow OrbitCamera:
// continuous viewport coordinates, (0, 0) at the top-left corner, y down, in a width × height
// viewport. As in Blender, the half of each ring behind the plane through its centre facing the
// eye is its back half: drawn dimmer, and picked only where no front half is near.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/base/math_types.h"
#include "core/view/orbit_camera.h"

namespace marionette::view {

struct Ring {
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitX();  // unit normal of the ring's plane: the rotation axis
  double radius = 1;          // metres
};

// Three rings about `centre`, one per column of `frame` (columns: the bone's local x, y, z axes
// in world space), of radius `radius_pixels` on screen at the centre's depth.
std::array<Ring, 3> AxisRings(const Vec3& centre, const Mat3& frame, double radius_pixels,
                              const OrbitCamera& camera, double height);

// `count` (≥ 3) points evenly round the ring, counter-clockwise about its axis; the first is
// where a fixed perpendicular of the axis meets the ring. The ring closes from the last back to
// the first.
std::vector<Vec3> RingPoints(const Ring& ring, int count);

// Whether `p` (a point of `ring`) is on its front half seen from `eye`.
bool OnFrontHalf(const Ring& ring, const Vec3& p, const Vec3& eye);

// The index of the ring whose projected curve (RingPoints with `count` points, joined) passes
// within radius_pixels of (x, y): the nearest front half within reach, else the nearest back half;
// −1 for none. Parts of a ring not in front of the camera are skipped.
int PickRing(const std::vector<Ring>& rings, const OrbitCamera& camera, double x, double y,
             double width, double height, double radius_pixels, int count = 96);

// A point of rings[index] good to grab on screen (viewport pixels): on its front half, as far as
// possible from the other rings' curves. Nothing when no point of its front half is in front of
// the camera.
std::optional<Eigen::Vector2d> RingGrabPoint(const std::vector<Ring>& rings, int index,
                                             const OrbitCamera& camera, double width, double height,
                                             int count = 96);

}  // namespace marionette::view
