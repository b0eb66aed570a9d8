// Loads a .gltf or .glb file into a tinygltf::Model: tinygltf parses the JSON and loads the
// buffers (external files, base64 data URIs, the GLB BIN chunk); nothing is decoded yet. Part of
// the glTF reader (gltf_reader.h); tinygltf stays inside core/io.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <string_view>

#include "core/base/result.h"

namespace marionette::io {

// The model of the glTF file at `path`. A file that starts with "glTF" (or is named *.glb) is
// binary glTF, whose container is checked first (glb_container.h); any other is JSON. Images are
// kept as their encoded bytes in Image::image (never decoded here); an external image that
// cannot be read keeps no bytes. External buffers and images are looked up only in the file's
// own folder (relative URIs, percent-decoded). extensionsRequired may name only extensions that
// concern materials and textures (KHR_materials_*, KHR_texture_*, EXT_texture_*).
//
// Before tinygltf runs, the GLB container (glb_container.h) and the JSON's syntax and integer
// properties (gltf_json_check.h) are checked. Errors are one line naming BaseName(path):
// "RiggedSimple.gltf: buffers[0]: cannot read RiggedSimple0.bin (looked in /data/RiggedSimple)",
// "...: buffers[0]: RiggedSimple0.bin has 6000 bytes, byteLength is 6128", the checks' errors,
// and tinygltf's other errors with their lines joined. tinygltf's warnings concern only images
// (gltf_material_reader.h names the ones that could not be read) and are dropped; an error tinygltf
// reports while still returning a model (a channel it dropped) fails the load, except its complaint
// about a skin without inverseBindMatrices, which glTF allows.
Result<tinygltf::Model> LoadGltfModel(const std::string& path);

// The same for the file's bytes already in memory, as if read from `path` (its name and folder).
Result<tinygltf::Model> LoadGltfModelFromBytes(std::string_view bytes, const std::string& path);

}  // namespace marionette::io
