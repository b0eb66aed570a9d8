// Picking: which bone (a segment) or IK handle (a point) is under the mouse in the 3D view.
//
// Positions are world space (metres). Pixels follow OrbitCamera: continuous viewport
// coordinates, (0, 0) at the top-left corner, y down, in a width × height viewport. A hit is a
// screen distance ≤ radius_pixels; among several hits the one nearest to the camera (smallest
// depth along the viewing direction) wins, then the smaller screen distance, then the lower index.
#pragma once

#include <vector>

#include "core/base/math_types.h"
#include "core/view/orbit_camera.h"

namespace marionette::view {

// The index of the segment tails[i] -> tips[i] (both #segments long, e.g. posed bone tails and
// tips) whose screen projection passes within radius_pixels of (x, y), compared by the depth of
// the segment's point nearest to (x, y) on screen; −1 for none. Segments are first clipped to
// the part between the camera's near and far planes (what OpenGL draws); a segment wholly outside
// is skipped.
int PickSegment(const std::vector<Vec3>& tails, const std::vector<Vec3>& tips,
                const OrbitCamera& camera, double x, double y, double width, double height,
                double radius_pixels);

// The index of the point (e.g. an IK handle) whose projection lies within radius_pixels of
// (x, y), the nearest to the camera when several do; −1 for none. Points not between the near
// and far planes are skipped.
int PickPoint(const std::vector<Vec3>& points, const OrbitCamera& camera, double x, double y,
              double width, double height, double radius_pixels);

}  // namespace marionette::view
