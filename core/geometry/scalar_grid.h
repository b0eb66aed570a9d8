// ScalarGrid: a scalar field sampled at the points of a regular 3D grid.
#pragma once

#include <cstdint>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::geometry {

struct ScalarGrid {
  Vec3 origin = Vec3::Zero();  // position of point (0, 0, 0), field units (e.g. metres)
  double spacing = 1.0;        // distance between neighbouring points along each axis
  int nx = 0, ny = 0, nz = 0;  // points per axis
  std::vector<double> values;  // nx * ny * nz samples, point (i, j, k) at Index(i, j, k)

  int64_t Index(int i, int j, int k) const {
    return i + static_cast<int64_t>(nx) * (j + static_cast<int64_t>(ny) * k);
  }
  Vec3 Point(int i, int j, int k) const { return origin + spacing * Vec3(i, j, k); }
  double At(int i, int j, int k) const { return values[static_cast<size_t>(Index(i, j, k))]; }
};

}  // namespace marionette::geometry
