#include "core/geometry/marching_tetrahedra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <tuple>

#include "core/geometry/mesh_topology.h"

namespace marionette::geometry {
namespace {

// Samples `field` on the grid of `n` points per axis spanning [-extent, extent]^3.
ScalarGrid Sample(const std::function<double(const Vec3&)>& field, int n, double extent) {
  ScalarGrid grid;
  grid.nx = grid.ny = grid.nz = n;
  grid.spacing = 2 * extent / (n - 1);
  grid.origin = Vec3::Constant(-extent);
  grid.values.resize(static_cast<size_t>(n) * n * n);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) grid.values[grid.Index(i, j, k)] = field(grid.Point(i, j, k));
    }
  }
  return grid;
}

double SignedVolume(const TriangleSoup& soup) {
  double volume = 0;
  for (Eigen::Index t = 0; t < soup.triangles.rows(); ++t) {
    const Vec3 a = soup.vertices.row(soup.triangles(t, 0));
    const Vec3 b = soup.vertices.row(soup.triangles(t, 1));
    const Vec3 c = soup.vertices.row(soup.triangles(t, 2));
    volume += a.dot(b.cross(c)) / 6;
  }
  return volume;
}

TEST(MarchingTetrahedra, SphereIsClosedOutwardAndOnTheSurface) {
  const double r = 0.7;
  const ScalarGrid grid = Sample([&](const Vec3& p) { return p.norm() - r; }, 33, 1.0);
  const TriangleSoup soup = MarchingTetrahedra(grid);
  const MeshTopology topology = AnalyzeMeshTopology(soup.triangles, soup.vertices.rows());
  EXPECT_TRUE(topology.IsClosedOrientedManifold());
  EXPECT_EQ(topology.EulerCharacteristic(), 2);
  EXPECT_EQ(topology.components, 1);
  // A linear field along each edge of the exact distance puts vertices on the sphere, up to the
  // chord error of the diagonal edges (≤ spacing² · √3 / r).
  for (Eigen::Index v = 0; v < soup.vertices.rows(); ++v) {
    EXPECT_NEAR(soup.vertices.row(v).norm(), r, 3 * grid.spacing * grid.spacing / r);
  }
  // Counter-clockwise from outside: a positive enclosed volume, close to 4/3 π r³.
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(SignedVolume(soup), exact, 0.02 * exact);
}

TEST(MarchingTetrahedra, TorusHasEulerCharacteristicZero) {
  const auto torus = [](const Vec3& p) {
    const double ring = std::hypot(p.x(), p.y()) - 0.6;
    return std::hypot(ring, p.z()) - 0.25;
  };
  const TriangleSoup soup = MarchingTetrahedra(Sample(torus, 41, 1.0));
  const MeshTopology topology = AnalyzeMeshTopology(soup.triangles, soup.vertices.rows());
  EXPECT_TRUE(topology.IsClosedOrientedManifold());
  EXPECT_EQ(topology.EulerCharacteristic(), 0);
}

TEST(MarchingTetrahedra, TwoBallsAreTwoComponents) {
  const auto balls = [](const Vec3& p) {
    return std::min((p - Vec3(0.5, 0, 0)).norm(), (p + Vec3(0.5, 0, 0)).norm()) - 0.3;
  };
  const TriangleSoup soup = MarchingTetrahedra(Sample(balls, 31, 1.0));
  const MeshTopology topology = AnalyzeMeshTopology(soup.triangles, soup.vertices.rows());
  EXPECT_TRUE(topology.IsClosedOrientedManifold());
  EXPECT_EQ(topology.components, 2);
  EXPECT_EQ(topology.EulerCharacteristic(), 4);
}

TEST(MarchingTetrahedra, SamplesExactlyZeroStayManifold) {
  // A box whose faces pass through grid points: many samples are exactly 0 (outside).
  const auto box = [](const Vec3& p) { return p.cwiseAbs().maxCoeff() - 0.5; };
  const TriangleSoup soup = MarchingTetrahedra(Sample(box, 9, 1.0));
  const MeshTopology topology = AnalyzeMeshTopology(soup.triangles, soup.vertices.rows());
  EXPECT_EQ(topology.boundary_edges, 0);
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.misoriented_edges, 0);
  EXPECT_GT(topology.triangle_count, 0);
  EXPECT_TRUE(topology.IsClosedOrientedManifold());
  EXPECT_EQ(topology.EulerCharacteristic(), 2);
  EXPECT_EQ(topology.components, 1);
  // Each crossed edge runs from an inside sample (−0.25) to a sample exactly 0 on the box, so its
  // vertex is that sample: every vertex lies on the box surface max|p| = 0.5.
  for (Eigen::Index v = 0; v < soup.vertices.rows(); ++v) {
    EXPECT_NEAR(soup.vertices.row(v).cwiseAbs().maxCoeff(), 0.5, 1e-15) << "vertex " << v;
  }
  // The field is linear on each tetrahedron, so the enclosed region is the union of the
  // tetrahedra of the 4 × 4 × 4 cells in the unit box [-0.5, 0.5]³ that have an inside corner
  // (each 1/384 of the box). With every cell split around its (−,−,−) to (+,+,+) diagonal, 60 of
  // the 384 have only corners on the box: 3 in each of the 12 cells along the 6 box edges where a
  // low face (−x, −y or −z) meets a high one, and 4 in each of the 6 corner cells other than the
  // (−,−,−) and (+,+,+) ones (36 + 24). Volume 1 − 60/384 = 27/32.
  EXPECT_NEAR(SignedVolume(soup), 27.0 / 32.0, 1e-12);
}

// How many vertices have no mirror image (x → −x) among the vertices, to 1e-12.
int UnmirroredVertices(const TriangleSoup& soup) {
  std::map<std::tuple<long, long, long>, int> seen;
  auto key = [](double x, double y, double z) {
    return std::make_tuple(std::lround(x * 1e9), std::lround(y * 1e9), std::lround(z * 1e9));
  };
  for (Eigen::Index v = 0; v < soup.vertices.rows(); ++v) {
    seen[key(soup.vertices(v, 0), soup.vertices(v, 1), soup.vertices(v, 2))] = 1;
  }
  int missing = 0;
  for (Eigen::Index v = 0; v < soup.vertices.rows(); ++v) {
    missing +=
        seen.count(key(-soup.vertices(v, 0), soup.vertices(v, 1), soup.vertices(v, 2))) ? 0 : 1;
  }
  return missing;
}

TEST(MarchingTetrahedra, MirroredSplitGivesAMirrorSymmetricMesh) {
  // Symmetric in x, not in y or z, so only the split decides the symmetry.
  const auto blob = [](const Vec3& p) {
    return std::min((p - Vec3(0.35, 0.1, 0.05)).norm(), (p - Vec3(-0.35, 0.1, 0.05)).norm()) - 0.4;
  };
  const ScalarGrid grid = Sample(blob, 21, 1.0);  // point i = 10 lies on x = 0
  EXPECT_EQ(UnmirroredVertices(MarchingTetrahedra(grid, 10)), 0);
  EXPECT_GT(UnmirroredVertices(MarchingTetrahedra(grid, 0)), 0);
  const TriangleSoup soup = MarchingTetrahedra(grid, 10);
  EXPECT_TRUE(AnalyzeMeshTopology(soup.triangles, soup.vertices.rows()).IsClosedOrientedManifold());
}

}  // namespace
}  // namespace marionette::geometry
