#include "core/geometry/mesh_topology.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace marionette::geometry {
namespace {

struct EdgeUse {
  int count = 0;
  int forward = 0;  // uses from the lower to the higher vertex index
};

int Find(std::vector<int>& parent, int v) {
  while (parent[static_cast<size_t>(v)] != v) {
    parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    v = parent[static_cast<size_t>(v)];
  }
  return v;
}

void CountEdges(const std::unordered_map<uint64_t, EdgeUse>& edges, MeshTopology* topology) {
  topology->edge_count = static_cast<int>(edges.size());
  for (const auto& [key, use] : edges) {
    if (use.count == 1) ++topology->boundary_edges;
    if (use.count > 2) ++topology->non_manifold_edges;
    if (use.count == 2 && use.forward != 1) ++topology->misoriented_edges;
  }
}

}  // namespace

std::vector<int> VertexComponents(const MatX3i& triangles, int vertex_count) {
  std::vector<int> parent(static_cast<size_t>(vertex_count));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(static_cast<size_t>(vertex_count), 0);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    for (int n = 0; n < 3; ++n) {
      const int from = triangles(t, n), to = triangles(t, (n + 1) % 3);
      used[static_cast<size_t>(from)] = 1;
      parent[static_cast<size_t>(Find(parent, from))] = Find(parent, to);
    }
  }
  std::vector<int> label(static_cast<size_t>(vertex_count), -1), root_label(parent.size(), -1);
  int next = 0;
  for (int v = 0; v < vertex_count; ++v) {
    if (!used[static_cast<size_t>(v)]) continue;
    int& root = root_label[static_cast<size_t>(Find(parent, v))];
    if (root < 0) root = next++;
    label[static_cast<size_t>(v)] = root;
  }
  return label;
}

MeshTopology AnalyzeMeshTopology(const MatX3i& triangles, int vertex_count) {
  MeshTopology topology;
  topology.triangle_count = static_cast<int>(triangles.rows());
  std::unordered_map<uint64_t, EdgeUse> edges;
  edges.reserve(static_cast<size_t>(triangles.rows()) * 2);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const int a = triangles(t, 0), b = triangles(t, 1), c = triangles(t, 2);
    if (a == b || b == c || a == c) ++topology.degenerate_triangles;
    for (int n = 0; n < 3; ++n) {
      const int from = triangles(t, n), to = triangles(t, (n + 1) % 3);
      const uint64_t lo = static_cast<uint64_t>(std::min(from, to));
      const uint64_t hi = static_cast<uint64_t>(std::max(from, to));
      EdgeUse& use = edges[(lo << 32) | hi];
      ++use.count;
      use.forward += from < to ? 1 : 0;
    }
  }
  CountEdges(edges, &topology);
  for (const int label : VertexComponents(triangles, vertex_count)) {
    if (label < 0) continue;
    ++topology.vertex_count;
    topology.components = std::max(topology.components, label + 1);
  }
  return topology;
}

}  // namespace marionette::geometry
