// Mesh: a triangle mesh in rest-pose space.
#pragma once

#include <string_view>
#include <vector>

#include "core/base/math_types.h"
#include "core/base/result.h"

namespace marionette::rig {

struct Mesh {
  MatX3d vertices;   // #V by 3, rest space
  MatX3i triangles;  // #F by 3, indices into vertices, counter-clockwise = front
  MatX3d normals;    // #V by 3, unit length (zero for vertices on no triangle)
  // Texture coordinates (glTF's: (0, 0) the image's top-left corner, (1, 1) its bottom-right),
  // #V by 2, or 0 rows when the mesh has none.
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> uvs;
  // The material of each triangle (#F, index into Rig::materials, −1 for none), or empty: none.
  std::vector<int> triangle_materials;

  int vertex_count() const { return static_cast<int>(vertices.rows()); }
  int triangle_count() const { return static_cast<int>(triangles.rows()); }
};

// Area-weighted vertex normals of `mesh` (#V by 3, unit; zero where a vertex touches no
// triangle of non-zero area).
MatX3d ComputeVertexNormals(const MatX3d& vertices, const MatX3i& triangles);

// Checks vertices are finite, triangle indices in range, and the texture coordinates and triangle
// materials none or one per vertex and triangle; errors name `file` and the element ("vertex 12",
// "face 7", "texture coordinates").
Status ValidateMesh(const Mesh& mesh, std::string_view file);

}  // namespace marionette::rig
