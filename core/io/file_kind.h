// What kind of file a path names, by its extension (any case).
#pragma once

#include <string>

namespace marionette::io {

// ".bvh": BVH motion capture.
bool IsBvhPath(const std::string& path);
// ".gltf" or ".glb": glTF 2.0.
bool IsGltfPath(const std::string& path);

}  // namespace marionette::io
