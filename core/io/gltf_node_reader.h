// Reads the node hierarchy of a glTF model (glTF 2.0 §3.5): local transforms, mesh and skin
// references, parents and children, and the scene's roots. Part of the glTF reader
// (gltf_reader.h); tinygltf stays inside core/io.
#pragma once

#include <tiny_gltf.h>

#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::io {

// Every node of `model`, in file order. Checks, with errors naming `file` and the node
// (`nodes[3] ("Hip")`): mesh and skin indices exist (a skin needs a mesh); translation, rotation,
// scale and matrix have 3, 4, 3 and 16 finite numbers; rotation is not zero (it is normalised);
// a matrix comes without translation/rotation/scale and has the last row 0 0 0 1; every child
// index exists and is listed once; no node has two parents ("nodes[3]: child of both nodes[0]
// and nodes[2]"); no cycles ("nodes[2]: is its own descendant (nodes[2] -> nodes[3] ->
// nodes[2])"). A matrix that is exactly translation · rotation · scale (positive scale, no
// shear, to 1e-12 of its largest entry) is decomposed into them; any other keeps has_matrix.
Result<std::vector<GltfNode>> ReadGltfNodes(const tinygltf::Model& model, std::string_view file);

// The root nodes to show: those of the default scene ("scene"), else of scenes[0], else every
// node without a parent, in index order. Scene nodes must exist, be roots (no parent) and be
// listed once.
Result<std::vector<int>> ReadGltfSceneRoots(const tinygltf::Model& model,
                                            const std::vector<GltfNode>& nodes,
                                            std::string_view file);

}  // namespace marionette::io
