// Writes a triangle mesh as a binary little-endian PLY 1.0 file, the layout ReadPly reads back.
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/rig/mesh.h"

namespace marionette::io {

// The PLY file of `mesh` (rest space, the mesh's units), byte for byte:
//
//   ply
//   format binary_little_endian 1.0
//   element vertex <#V>
//   property double x            (then y, z)
//   property double nx           (then ny, nz; only when mesh.normals has #V rows)
//   element face <#F>
//   property list uchar int vertex_indices
//   end_header
//
// then #V records of 3 (or 6) little-endian float64 (x y z [nx ny nz]) and #F records of a uint8
// count 3 followed by 3 little-endian int32 vertex indices, in mesh order.
std::string PlyBytes(const rig::Mesh& mesh);

// Writes PlyBytes(mesh) to `path` atomically (WriteFileAtomic); errors name the file.
Status WritePly(const rig::Mesh& mesh, const std::string& path);

}  // namespace marionette::io
