// Reads the skins of a glTF model (glTF 2.0 §3.7.3) and checks the joint values of the skinned
// meshes against them. Part of the glTF reader (gltf_reader.h); tinygltf stays inside core/io.
#pragma once

#include <tiny_gltf.h>

#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::io {

// Every skin of `model`, in file order. Checks, with errors naming `file` and the skin
// (`skins[0] ("Armature")`): at least one joint; every joint an existing node, listed once;
// skeleton an existing node when given; inverseBindMatrices (MAT4 FLOAT) with one matrix per
// joint, each with the last row 0 0 0 1. Without inverseBindMatrices every matrix is identity.
Result<std::vector<GltfSkin>> ReadGltfSkins(const tinygltf::Model& model, std::string_view file);

// For every node with both a mesh and a skin: each joint value (all 8 slots, as the
// specification requires unused slots to hold 0) of each primitive of its mesh is below the
// skin's joint count. `scene` has its nodes, meshes and skins read.
Status CheckGltfSkinnedJoints(const GltfScene& scene, std::string_view file);

}  // namespace marionette::io
