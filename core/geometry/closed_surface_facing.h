// Which way a closed surface's triangles wind seen from outside, so a renderer may skip the
// faces turned away from the eye (back-face culling), which can never show on such a surface.
#pragma once

#include "core/base/math_types.h"

namespace marionette::geometry {

enum class SurfaceFacing {
  kUnknown,           // open, non-manifold, misoriented, mixed or flat: draw every face
  kCounterClockwise,  // every part winds counter-clockwise seen from outside (OpenGL's front)
  kClockwise,         // every part winds clockwise seen from outside
};

// `vertices`: #V by 3 (any space, any units); `triangles`: #F by 3 indices into them. A part is
// a connected set of triangles; each must be a closed oriented manifold (MeshTopology) whose
// enclosed signed volume (Σ a·(b×c)/6 over its triangles, counter-clockwise positive) is above
// 1e-9 of its bounding box's, with the same sign for every part.
SurfaceFacing ClosedSurfaceFacing(const MatX3d& vertices, const MatX3i& triangles);

}  // namespace marionette::geometry
