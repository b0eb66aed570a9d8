// RgbaImage: decoded 8-bit pixels, 4 channels, as a material's texture is drawn.
#pragma once

#include <cstdint>
#include <vector>

namespace marionette::image {

// width × height texels, row-major from the top row (glTF's texture coordinates: (0, 0) is the
// top-left corner), 4 bytes each: red, green, blue (sRGB-encoded, as base-colour images are)
// and alpha (linear). Empty (0 × 0) when there is no image.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;  // width × height × 4

  bool empty() const { return width == 0 || height == 0; }
};

}  // namespace marionette::image
