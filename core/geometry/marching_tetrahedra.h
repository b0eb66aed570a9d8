// The zero level set of a sampled scalar field as a triangle mesh, by marching tetrahedra.
#pragma once

#include "core/base/math_types.h"
#include "core/geometry/scalar_grid.h"

namespace marionette::geometry {

struct TriangleSoup {
  MatX3d vertices;   // #V by 3, in the grid's space
  MatX3i triangles;  // #F by 3, counter-clockwise seen from outside (the side where f > 0)
};

// The surface {f = 0} of `grid`, inside where f < 0 (a sample exactly 0 counts as outside).
//
// Every grid cell is split into 6 tetrahedra around a main diagonal; on each tetrahedron the field
// is linear, so the surface is one triangle or one quad (two triangles) per crossed tetrahedron,
// with one vertex per crossed grid edge (shared by every triangle on that edge). Cells whose
// x index is below `mirror_cell` use the split mirrored in x, so a field whose samples are
// symmetric about the grid plane i = mirror_cell gives a mesh that is its own mirror image in
// that plane. Pass 0 for no mirrored cells.
//
// When every sample on the grid's boundary is > 0, the result is closed and edge-manifold: every
// edge belongs to exactly two triangles, traversed in opposite directions.
TriangleSoup MarchingTetrahedra(const ScalarGrid& grid, int mirror_cell = 0);

}  // namespace marionette::geometry
