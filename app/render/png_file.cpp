#include "app/render/png_file.h"

#include <stb/stb_image_write.h>

#include "core/io/write_file_atomic.h"

namespace marionette::render {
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

Status WritePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba) {
  const std::string bytes = EncodePng(width, height, rgba);
  if (bytes.empty()) return Error{path + ": PNG encoding failed"};
  return io::WriteFileAtomic(path, bytes);
}

}  // namespace marionette::render
