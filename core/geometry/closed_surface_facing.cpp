#include "core/geometry/closed_surface_facing.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/geometry/mesh_topology.h"

namespace marionette::geometry {
namespace {

// Per part: the signed volume (about its first vertex, for precision far from the origin) and
// the bounding box.
struct Part {
  bool started = false;
  Vec3 origin = Vec3::Zero();
  double volume = 0;
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
};

std::vector<Part> MeasureParts(const MatX3d& vertices, const MatX3i& triangles) {
  const std::vector<int> label = VertexComponents(triangles, static_cast<int>(vertices.rows()));
  int count = 0;
  for (const int l : label) count = std::max(count, l + 1);
  std::vector<Part> parts(static_cast<size_t>(count));
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    Part& part = parts[static_cast<size_t>(label[static_cast<size_t>(triangles(t, 0))])];
    const Vec3 a = vertices.row(triangles(t, 0)), b = vertices.row(triangles(t, 1)),
               c = vertices.row(triangles(t, 2));
    if (!part.started) part.origin = a;
    part.started = true;
    part.volume += (a - part.origin).dot((b - part.origin).cross(c - part.origin)) / 6;
    for (const Vec3& p : {a, b, c}) {
      part.lo = part.lo.cwiseMin(p);
      part.hi = part.hi.cwiseMax(p);
    }
  }
  return parts;
}

}  // namespace

SurfaceFacing ClosedSurfaceFacing(const MatX3d& vertices, const MatX3i& triangles) {
  if (triangles.rows() == 0 || vertices.rows() == 0 || !vertices.allFinite()) {
    return SurfaceFacing::kUnknown;
  }
  if (!AnalyzeMeshTopology(triangles, static_cast<int>(vertices.rows()))
           .IsClosedOrientedManifold()) {
    return SurfaceFacing::kUnknown;
  }
  int positive = 0, negative = 0;
  const std::vector<Part> parts = MeasureParts(vertices, triangles);
  for (const Part& part : parts) {
    const Vec3 size = part.hi - part.lo;
    const double floor = 1e-9 * size.x() * size.y() * size.z();
    if (part.volume > floor && part.volume > 0) ++positive;
    if (part.volume < -floor && part.volume < 0) ++negative;
  }
  const int n = static_cast<int>(parts.size());
  if (positive == n) return SurfaceFacing::kCounterClockwise;
  if (negative == n) return SurfaceFacing::kClockwise;
  return SurfaceFacing::kUnknown;
}

}  // namespace marionette::geometry
