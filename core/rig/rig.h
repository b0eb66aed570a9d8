// Rig: a skeleton with an optional skinned mesh (mesh vertices and weights in rest space).
#pragma once

#include <string>

#include "core/rig/mesh.h"
#include "core/rig/skeleton.h"
#include "core/rig/skin_weights.h"

namespace marionette::rig {

struct Rig {
  std::string name;  // e.g. the file name without extension
  Skeleton skeleton;
  Mesh mesh;            // may be empty (0 vertices)
  SkinWeights weights;  // empty, or one entry per mesh vertex

  bool has_mesh() const { return mesh.vertex_count() > 0; }
  bool has_weights() const { return !weights.empty(); }
};

}  // namespace marionette::rig
