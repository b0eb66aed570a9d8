#include "core/character/body_mesh.h"

#include <cmath>

#include "core/geometry/marching_tetrahedra.h"

namespace marionette::character {
namespace {

// Samples the field with two empty cells of margin; x columns mirror about column `*mirror`.
geometry::ScalarGrid SampleField(const BodyShape& shape, double h, int* mirror) {
  const Vec3 lo = shape.BoxMin(), hi = shape.BoxMax();
  const int half = static_cast<int>(std::ceil(hi.x() / h)) + 2;
  geometry::ScalarGrid grid;
  grid.spacing = h;
  grid.nx = 2 * half + 1;
  grid.ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h)) + 5;
  grid.nz = static_cast<int>(std::ceil((hi.z() - lo.z()) / h)) + 5;
  grid.origin = Vec3(-half * h, lo.y() - 2 * h, lo.z() - 2 * h);
  grid.values.resize(static_cast<size_t>(grid.nx) * grid.ny * grid.nz);
  for (int k = 0; k < grid.nz; ++k) {
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = half; i < grid.nx; ++i) {
        const Vec3 p(h * (i - half), grid.origin.y() + h * j, grid.origin.z() + h * k);
        const double value = shape.Field(p);
        grid.values[static_cast<size_t>(grid.Index(i, j, k))] = value;
        grid.values[static_cast<size_t>(grid.Index(2 * half - i, j, k))] = value;
      }
    }
  }
  *mirror = half;
  return grid;
}

// Moves p onto the zero level set by Newton steps along the gradient.
Vec3 ProjectToSurface(const BodyShape& shape, Vec3 p) {
  for (int step = 0; step < 2; ++step) {
    const Vec3 g = shape.Gradient(p);
    const double g2 = g.squaredNorm();
    if (!(g2 > 1e-12)) break;
    p -= (shape.Field(p) / g2) * g;
  }
  return p;
}

}  // namespace

rig::Mesh BodyMesh(const BodyShape& shape, double cell_size) {
  int mirror = 0;
  const geometry::ScalarGrid grid = SampleField(shape, cell_size, &mirror);
  geometry::TriangleSoup soup = geometry::MarchingTetrahedra(grid, mirror);
  rig::Mesh mesh;
  mesh.vertices = std::move(soup.vertices);
  mesh.triangles = std::move(soup.triangles);
  mesh.normals.resize(mesh.vertices.rows(), 3);
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    const Vec3 p = ProjectToSurface(shape, mesh.vertices.row(v).transpose());
    mesh.vertices.row(v) = p.transpose();
    mesh.normals.row(v) = shape.Gradient(p).normalized().transpose();
  }
  return mesh;
}

}  // namespace marionette::character
