#include "core/rig/mesh.h"

#include <gtest/gtest.h>

namespace marionette::rig {
namespace {

TEST(Mesh, NormalsOfAnAxisAlignedTriangleAndAnIsolatedVertex) {
  MatX3d vertices(4, 3);
  vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5;
  MatX3i triangles(1, 3);
  triangles << 0, 1, 2;
  const MatX3d normals = ComputeVertexNormals(vertices, triangles);
  for (int v = 0; v < 3; ++v) EXPECT_TRUE(normals.row(v).isApprox(Eigen::RowVector3d(0, 0, 1)));
  EXPECT_TRUE(normals.row(3).isZero());
}

TEST(Mesh, NormalsAreAreaWeighted) {
  // Two triangles share vertex 0: a unit one facing +z and one of twice the area facing +x.
  MatX3d vertices(5, 3);
  vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1;
  MatX3i triangles(2, 3);
  triangles << 0, 1, 2, 0, 3, 4;
  const MatX3d normals = ComputeVertexNormals(vertices, triangles);
  EXPECT_TRUE(normals.row(0).isApprox(Eigen::RowVector3d(2, 0, 1).normalized()));
}

TEST(Mesh, ValidationNamesTheFace) {
  Mesh mesh;
  mesh.vertices = MatX3d::Zero(3, 3);
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 0, 1, 3;
  Status status = ValidateMesh(mesh, "m.ply");
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "m.ply: face 1: vertex index 3 out of range [0, 3)");
  mesh.triangles(1, 2) = 2;
  EXPECT_TRUE(ValidateMesh(mesh, "m.ply").ok());
  mesh.vertices(2, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(ValidateMesh(mesh, "m.ply").ok());
}

}  // namespace
}  // namespace marionette::rig
