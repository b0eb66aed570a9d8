// Writes a GltfScene (gltf_scene.h) as glTF 2.0: binary .glb, or .gltf with its one buffer as a
// base64 data URI, so either is a single file written atomically.
//
// Every accessor is FLOAT (positions, normals, UVs, weights, inverse bind matrices, animation
// times and values) except indices (UNSIGNED_INT) and joints (UNSIGNED_SHORT), each in its own
// 4-byte-aligned bufferView (targets ARRAY_BUFFER / ELEMENT_ARRAY_BUFFER for vertex data).
// POSITION and animation inputs carry min/max as the specification requires. JOINTS_1/WEIGHTS_1
// are written only when a vertex uses slots 5–8. Node transforms are written as TRS (a node with
// has_matrix as its matrix). Weights are renormalised in float so they sum to 1 there too. The
// default scene lists scene_roots, or every root node when scene_roots is empty. Each image's
// bytes go into a bufferView of their own with their MIME type, sampled by one texture (default
// sampler); materials carry the base colour (factor and texture) and are written as dielectrics
// (metallic 0, roughness 1).
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::io {

// The file's bytes: GLB when `binary`, else .gltf JSON text.
std::string GltfBytes(const GltfScene& scene, bool binary);

// Writes GltfBytes to `path` (.glb: binary; anything else: .gltf text) atomically: on failure
// the old file is unchanged and the error names the file.
Status WriteGltf(const GltfScene& scene, const std::string& path);

}  // namespace marionette::io
