// The skin of a BodyShape as a closed triangle mesh (rest space, metres).
#pragma once

#include "core/character/body_shape.h"
#include "core/rig/mesh.h"

namespace marionette::character {

// Meshes the zero level set of `shape` by marching tetrahedra on a grid of `cell_size` metres
// whose point column i = M lies on x = 0 (the mesh is its own mirror image in x = 0), then moves
// every vertex onto the surface by two Newton steps along the field's gradient. Normals are the
// normalised gradient. The result is closed and manifold (see MarchingTetrahedra).
rig::Mesh BodyMesh(const BodyShape& shape, double cell_size);

}  // namespace marionette::character
