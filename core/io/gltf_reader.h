// Reads glTF 2.0 assets (.gltf with external .bin files or base64 data URIs, and binary .glb)
// into a GltfScene (core/io/gltf_scene.h): nodes, meshes, skins and animations, every accessor
// decoded and validated. tinygltf parses the JSON and loads the buffers; this reader decodes and
// checks everything it keeps. Materials, textures (never decoded), cameras, morph targets and
// attributes other than those of GltfPrimitive are ignored.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::io {

// The scene of the glTF file at `path` (glTF 2.0 specification; units as stored, metres by the
// specification). Every problem is an Error of one line naming BaseName(path) and the place:
// the property by its JSON path, with the object's name when it has one, and the accessor:
//   "RiggedSimple.gltf: buffers[0]: cannot read RiggedSimple0.bin (looked in /data/RiggedSimple)"
//   "RiggedSimple.gltf: accessors[4]: count 96 × 16 bytes runs past the end of bufferViews[3]
//    (1024 bytes)"
//   `Walk.glb: animations[0] ("Walk").samplers[2].input: accessors[9]: element 3 is not finite
//    (nan)`
//   `Walk.glb: nodes[4] ("Hand"): is its own descendant (nodes[4] -> nodes[5] -> nodes[4])`
// What is checked: gltf_model_loader.h (file, GLB container, JSON syntax and integer
// properties, buffers, required extensions), gltf_accessor_reader.h (every accessor used),
// gltf_node_reader.h (transforms, hierarchy, scene roots), gltf_mesh_reader.h (TRIANGLES only,
// attributes, indices in range), gltf_skin_reader.h (joints, inverse bind matrices, joint values
// of skinned primitives below the skin's joint count), gltf_animation_reader.h (channels,
// samplers, key times and values).
Result<GltfScene> ReadGltf(const std::string& path);

// The same for the file's bytes already in memory, as if read from `path`: errors name its base
// name, external buffers are looked up in its folder, a ".glb" name means binary glTF.
Result<GltfScene> ParseGltf(std::string_view bytes, const std::string& path);

}  // namespace marionette::io
