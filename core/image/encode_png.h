// Encoding RGBA pixels as a PNG file's bytes (stb_image_write).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace marionette::image {

// The PNG file's bytes for width × height RGBA pixels (row 0 at the top, 4 bytes a texel);
// "" when encoding fails.
std::string EncodePng(int width, int height, const std::vector<uint8_t>& rgba);

}  // namespace marionette::image
