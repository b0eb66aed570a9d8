// Rig: a skeleton with an optional skinned mesh (mesh vertices and weights in rest space) and
// its materials.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/rig/material.h"
#include "core/rig/mesh.h"
#include "core/rig/skeleton.h"
#include "core/rig/skin_weights.h"

namespace marionette::rig {

struct Rig {
  std::string name;  // e.g. the file name without extension
  Skeleton skeleton;
  Mesh mesh;            // may be empty (0 vertices)
  SkinWeights weights;  // empty, or one entry per mesh vertex
  // What Mesh::triangle_materials index, and the images they sample (shared: a rig's copies keep
  // one decoded image).
  std::vector<Material> materials;
  std::vector<std::shared_ptr<const Texture>> textures;

  bool has_mesh() const { return mesh.vertex_count() > 0; }
  bool has_weights() const { return !weights.empty(); }
};

}  // namespace marionette::rig
