// Reading a PNG back in tests (stb_image): its size and RGB pixels.
#pragma once

#include <string>
#include <vector>

namespace marionette::testing {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row 0 at the top, 3 bytes a pixel
};

// The PNG at `path`; an empty image (0 × 0) when it cannot be read.
Image ReadPng(const std::string& path);

}  // namespace marionette::testing
