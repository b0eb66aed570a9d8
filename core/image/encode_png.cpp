#include "core/image/encode_png.h"

#include <stb/stb_image_write.h>

namespace marionette::image {
namespace {

void AppendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<size_t>(size));
}

}  // namespace

std::string EncodePng(int width, int height, const std::vector<uint8_t>& rgba) {
  std::string bytes;
  if (stbi_write_png_to_func(AppendBytes, &bytes, width, height, 4, rgba.data(), width * 4) == 0) {
    return "";
  }
  return bytes;
}

}  // namespace marionette::image
