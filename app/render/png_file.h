// Writing RGBA images as PNG files (image::EncodePng), atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace marionette::render {

// Writes width × height RGBA pixels (row 0 at the top) to `path` as a PNG, through
// io::WriteFileAtomic (an existing file is replaced only by a complete new one).
Status WritePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);

}  // namespace marionette::render
