#include "core/geometry/marching_tetrahedra.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace marionette::geometry {
namespace {

// Cell corners are numbered by bits: bit 0 = +x, bit 1 = +y, bit 2 = +z.
// The 6 tetrahedra around the diagonal 0-7: one per order of the axis steps from corner 0.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra = {{
    {0, 1, 3, 7},
    {0, 1, 5, 7},
    {0, 2, 3, 7},
    {0, 2, 6, 7},
    {0, 4, 5, 7},
    {0, 4, 6, 7},
}};

class SurfaceBuilder {
 public:
  explicit SurfaceBuilder(const ScalarGrid& grid) : grid_(grid) {}

  void AddCell(int i, int j, int k, bool mirrored) {
    std::array<int64_t, 8> point;
    std::array<double, 8> value;
    int inside = 0;
    for (int c = 0; c < 8; ++c) {
      point[c] = grid_.Index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
      value[c] = grid_.values[static_cast<size_t>(point[c])];
      inside += value[c] < 0 ? 1 : 0;
    }
    if (inside == 0 || inside == 8) return;
    for (const auto& tet : kTetrahedra) {
      std::array<int, 4> corners;
      for (int n = 0; n < 4; ++n) corners[n] = mirrored ? (tet[n] ^ 1) : tet[n];
      AddTetrahedron(corners, point, value);
    }
  }

  TriangleSoup Take() {
    TriangleSoup soup;
    soup.vertices.resize(static_cast<Eigen::Index>(positions_.size()), 3);
    for (size_t v = 0; v < positions_.size(); ++v) {
      soup.vertices.row(static_cast<Eigen::Index>(v)) = positions_[v].transpose();
    }
    soup.triangles.resize(static_cast<Eigen::Index>(triangles_.size()), 3);
    for (size_t t = 0; t < triangles_.size(); ++t) {
      for (int n = 0; n < 3; ++n)
        soup.triangles(static_cast<Eigen::Index>(t), n) = triangles_[t][n];
    }
    return soup;
  }

 private:
  struct EdgeEnd {
    int64_t point;  // grid index
    double value;
    Vec3 position;  // cell-local corner position, for orientation only
  };

  static Vec3 CornerOffset(int c) { return Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1); }

  void AddTetrahedron(const std::array<int, 4>& corners, const std::array<int64_t, 8>& point,
                      const std::array<double, 8>& value) {
    std::vector<EdgeEnd> in, out;
    for (int c : corners) {
      EdgeEnd end{point[c], value[c], CornerOffset(c)};
      (value[c] < 0 ? in : out).push_back(end);
    }
    if (in.empty() || out.empty()) return;
    // From the inside corners towards the outside ones: the triangles' front side.
    Vec3 outward = Vec3::Zero();
    for (const EdgeEnd& e : out) outward += e.position / static_cast<double>(out.size());
    for (const EdgeEnd& e : in) outward -= e.position / static_cast<double>(in.size());
    if (in.size() == 1 || out.size() == 1) {
      const EdgeEnd& lone = in.size() == 1 ? in[0] : out[0];
      const std::vector<EdgeEnd>& others = in.size() == 1 ? out : in;
      EmitPolygon({{{lone, others[0]}, {lone, others[1]}, {lone, others[2]}}}, 3, outward);
    } else {
      // The four crossed edges form a cycle: each shares a corner with the next.
      EmitPolygon({{{in[0], out[0]}, {in[0], out[1]}, {in[1], out[1]}, {in[1], out[0]}}}, 4,
                  outward);
    }
  }

  using Edge = std::pair<EdgeEnd, EdgeEnd>;

  void EmitPolygon(const std::array<Edge, 4>& edges, int count, const Vec3& outward) {
    // Orientation from the edge midpoints: distinct, never degenerate, and on the right sides.
    auto midpoint = [&](int n) {
      return 0.5 * (edges[n].first.position + edges[n].second.position);
    };
    const Vec3 normal = (midpoint(1) - midpoint(0)).cross(midpoint(2) - midpoint(0));
    const bool flip = normal.dot(outward) < 0;
    std::array<int, 4> ids;
    for (int n = 0; n < count; ++n) ids[n] = EdgeVertex(edges[n].first, edges[n].second);
    for (int n = 1; n + 1 < count; ++n) {
      if (flip) {
        triangles_.push_back({ids[0], ids[n + 1], ids[n]});
      } else {
        triangles_.push_back({ids[0], ids[n], ids[n + 1]});
      }
    }
  }

  // The vertex where the field crosses zero on the grid edge a-b (one per edge).
  int EdgeVertex(EdgeEnd a, EdgeEnd b) {
    if (a.point > b.point) std::swap(a, b);
    const uint64_t key =
        static_cast<uint64_t>(a.point) * static_cast<uint64_t>(grid_.values.size()) +
        static_cast<uint64_t>(b.point);
    auto [it, inserted] = edge_vertex_.try_emplace(key, static_cast<int>(positions_.size()));
    if (inserted) {
      const double t = a.value / (a.value - b.value);
      const Vec3 pa = PointOf(a.point), pb = PointOf(b.point);
      positions_.push_back(pa + t * (pb - pa));
    }
    return it->second;
  }

  Vec3 PointOf(int64_t index) const {
    const int64_t nx = grid_.nx, ny = grid_.ny;
    return grid_.Point(static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
                       static_cast<int>(index / (nx * ny)));
  }

  const ScalarGrid& grid_;
  std::unordered_map<uint64_t, int> edge_vertex_;
  std::vector<Vec3> positions_;
  std::vector<std::array<int, 3>> triangles_;
};

}  // namespace

TriangleSoup MarchingTetrahedra(const ScalarGrid& grid, int mirror_cell) {
  SurfaceBuilder builder(grid);
  for (int k = 0; k + 1 < grid.nz; ++k) {
    for (int j = 0; j + 1 < grid.ny; ++j) {
      for (int i = 0; i + 1 < grid.nx; ++i) builder.AddCell(i, j, k, i < mirror_cell);
    }
  }
  return builder.Take();
}

}  // namespace marionette::geometry
