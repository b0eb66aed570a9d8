#include "app/render/png_file.h"

#include "core/image/encode_png.h"
#include "core/io/write_file_atomic.h"

namespace marionette::render {

Status WritePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba) {
  const std::string bytes = image::EncodePng(width, height, rgba);
  if (bytes.empty()) return Error{path + ": PNG encoding failed"};
  return io::WriteFileAtomic(path, bytes);
}

}  // namespace marionette::render
