#include "core/geometry/mesh_topology.h"

#include <gtest/gtest.h>

namespace marionette::geometry {
namespace {

MatX3i Tetrahedron() {
  MatX3i t(4, 3);
  t << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  return t;
}

TEST(MeshTopology, TetrahedronIsAClosedSphere) {
  const MeshTopology topology = AnalyzeMeshTopology(Tetrahedron(), 4);
  EXPECT_EQ(topology.vertex_count, 4);
  EXPECT_EQ(topology.edge_count, 6);
  EXPECT_EQ(topology.triangle_count, 4);
  EXPECT_EQ(topology.EulerCharacteristic(), 2);
  EXPECT_EQ(topology.components, 1);
  EXPECT_TRUE(topology.IsClosedOrientedManifold());
}

TEST(MeshTopology, SingleTriangleHasThreeBoundaryEdges) {
  MatX3i t(1, 3);
  t << 0, 1, 2;
  const MeshTopology topology = AnalyzeMeshTopology(t, 5);  // vertices 3 and 4 unused
  EXPECT_EQ(topology.vertex_count, 3);
  EXPECT_EQ(topology.boundary_edges, 3);
  EXPECT_EQ(topology.EulerCharacteristic(), 1);
  EXPECT_FALSE(topology.IsClosedOrientedManifold());
}

TEST(MeshTopology, FlippedTriangleMisorientsItsThreeEdges) {
  MatX3i t = Tetrahedron();
  std::swap(t(2, 0), t(2, 1));
  const MeshTopology topology = AnalyzeMeshTopology(t, 4);
  EXPECT_EQ(topology.misoriented_edges, 3);
  EXPECT_EQ(topology.boundary_edges, 0);
  EXPECT_FALSE(topology.IsClosedOrientedManifold());
}

TEST(MeshTopology, ThreeTrianglesOnOneEdgeAreNonManifold) {
  MatX3i t(3, 3);
  t << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const MeshTopology topology = AnalyzeMeshTopology(t, 5);
  EXPECT_EQ(topology.non_manifold_edges, 1);
}

TEST(MeshTopology, CountsComponentsAndDegenerateTriangles) {
  MatX3i t(9, 3);
  t.topRows(4) = Tetrahedron();
  t.middleRows(4, 4) = Tetrahedron().array() + 4;
  t.row(8) << 8, 8, 9;
  const MeshTopology topology = AnalyzeMeshTopology(t, 10);
  EXPECT_EQ(topology.components, 3);
  EXPECT_EQ(topology.degenerate_triangles, 1);
}

}  // namespace
}  // namespace marionette::geometry
