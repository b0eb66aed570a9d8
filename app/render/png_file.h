// Writing RGBA images as PNG files (stb_image_write), atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace marionette::render {

// The PNG file's bytes for width × height RGBA pixels (row 0 at the top); "" when encoding fails.
std::string EncodePng(int width, int height, const std::vector<uint8_t>& rgba);

// Writes width × height RGBA pixels (row 0 at the top) to `path` as a PNG, through
// io::WriteFileAtomic (an existing file is replaced only by a complete new one).
Status WritePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);

}  // namespace marionette::render
