// Reads the meshes of a glTF model (glTF 2.0 §3.7.2): per primitive the positions, normals,
// first texture coordinates, triangles and skinning influences. Part of the glTF reader
// (gltf_reader.h); tinygltf stays inside core/io.
#pragma once

#include <tiny_gltf.h>

#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::io {

// Every mesh of `model`, in file order. Per primitive (errors name `file` and the place,
// `meshes[0] ("Body").primitives[1]`, plus the accessor for accessor problems):
// - mode must be TRIANGLES (4);
// - POSITION (VEC3 FLOAT) is required and gives the vertex count #V; NORMAL (VEC3 FLOAT),
//   TEXCOORD_0 (VEC2 FLOAT or normalized UNSIGNED_BYTE/SHORT), JOINTS_0/1 (VEC4 UNSIGNED_BYTE
//   or UNSIGNED_SHORT) and WEIGHTS_0/1 (VEC4 FLOAT or normalized UNSIGNED_BYTE/SHORT) must have
//   #V elements; JOINTS_n and WEIGHTS_n come in pairs; sets beyond 1 (more than 8 influences)
//   are refused; other attributes and morph targets are ignored;
// - indices (SCALAR UNSIGNED_BYTE/SHORT/INT): a multiple of 3, each below #V; without indices,
//   #V must be a multiple of 3.
// Joint values are not checked against a skin here: see CheckGltfSkinnedJoints.
Result<std::vector<GltfMesh>> ReadGltfMeshes(const tinygltf::Model& model, std::string_view file);

}  // namespace marionette::io
