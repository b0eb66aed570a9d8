// Combinatorial checks of a triangle mesh: closedness, manifold edges, orientation, components.
#pragma once

#include <vector>

#include "core/base/math_types.h"

namespace marionette::geometry {

struct MeshTopology {
  int vertex_count = 0;  // vertices used by at least one triangle
  int edge_count = 0;    // distinct undirected edges
  int triangle_count = 0;
  int boundary_edges = 0;        // edges of exactly one triangle
  int non_manifold_edges = 0;    // edges of three or more triangles
  int misoriented_edges = 0;     // two-triangle edges traversed the same way by both
  int degenerate_triangles = 0;  // triangles that repeat a vertex index
  int components = 0;            // connected parts (through shared vertices)

  // V − E + F; 2 for each closed genus-0 part.
  int EulerCharacteristic() const { return vertex_count - edge_count + triangle_count; }
  // Every edge shared by exactly two triangles in opposite directions, no degenerate triangle.
  bool IsClosedOrientedManifold() const {
    return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0 &&
           degenerate_triangles == 0;
  }
};

// The connected part of each of the #V = `vertex_count` vertices through `triangles` (#F by 3):
// labels 0, 1, ... in the order of each part's lowest vertex; -1 for a vertex no triangle uses.
std::vector<int> VertexComponents(const MatX3i& triangles, int vertex_count);

// The topology of `triangles` (#F by 3 indices into #V = `vertex_count` vertices).
MeshTopology AnalyzeMeshTopology(const MatX3i& triangles, int vertex_count);

}  // namespace marionette::geometry
