// Checks a glTF JSON document before tinygltf reads it: its syntax (errors as the other JSON
// readers give them, with line, column and path) and its integer properties. tinygltf silently
// drops an optional integer that is not one ("byteOffset": 4.0 reads as 0, "skin": 0.5 as no
// skin) and truncates one beyond the int range ("mesh": 4294967296 reads as mesh 0); this pass
// turns those into errors. Part of the glTF reader (gltf_reader.h).
#pragma once

#include <string_view>

#include "core/base/result.h"

namespace marionette::io {

// Syntax errors as JsonDocument::Parse words them ("Walk.gltf: line 4, column 21 (in nodes[0]):
// syntax error while parsing object key - unexpected ','; expected string literal"). Every
// number under an integer property of glTF 2.0 (indices such as "mesh", "children", "joints",
// "bufferView", the values of "attributes" and of morph "targets"; "byteOffset", "byteLength",
// "byteStride", "count", "componentType", "mode", ...) must be an integer ≥ 0, at most
// 2147483647 unless it is a byte offset, byte length or count. "extensions" and "extras" are not
// looked into. Arrays and objects may nest at most 256 deep (the error names the top-level
// property they are in). Errors name `file` and the JSON path: "Walk.gltf: nodes[3].mesh: 0.5 is
// not an integer", "Walk.gltf: accessors[2].byteOffset: -4 is negative", "Walk.gltf: extras:
// arrays and objects nested more than 256 deep".
Status CheckGltfJson(std::string_view json, std::string_view file);

}  // namespace marionette::io
