// The container layout of a binary glTF file (GLB, glTF 2.0 §4.4), checked before tinygltf
// reads it, so that a truncated or malformed file gives a precise error and is never read past
// its end. Part of the glTF reader (gltf_reader.h).
#pragma once

#include <cstdint>
#include <string_view>

#include "core/base/result.h"

namespace marionette::io {

// True when `bytes` start with the GLB magic "glTF".
bool HasGlbMagic(std::string_view bytes);

// Where a checked GLB's parts are.
struct GlbLayout {
  uint32_t length = 0;    // from the header, ≤ the file size (bytes after it are ignored)
  std::string_view json;  // the JSON chunk's data, a view into the checked bytes
};

// Checks the GLB layout of `bytes`. Layout: a 12-byte header (magic "glTF", version 2, length),
// then chunks of (uint32 length, uint32 type, data), little-endian: chunk 0 of type JSON, not
// empty; an optional chunk 1 of type BIN, not empty; chunk lengths multiples of 4; every chunk
// inside the length. Errors name `file`: "truncated GLB: the header says 15104 bytes, the file has
// 9000", "GLB chunk 1 (BIN): 11136 bytes at byte 3968 run past the GLB length 15104".
Result<GlbLayout> CheckGlbContainer(std::string_view bytes, std::string_view file);

}  // namespace marionette::io
