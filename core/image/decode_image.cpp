#include "core/image/decode_image.h"

#include <stb/stb_image.h>

#include <cstring>
#include <limits>
#include <string>

namespace marionette::image {
namespace {

constexpr int kMaxSide = 16384;  // texels; what OpenGL implementations commonly hold

Error DecodeError(std::string_view name, const std::string& what) {
  return Error{std::string(name) + ": " + what};
}

}  // namespace

Result<RgbaImage> DecodeImage(std::span<const uint8_t> bytes, std::string_view name) {
  if (bytes.empty()) return DecodeError(name, "the image is empty (0 bytes)");
  if (bytes.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
    return DecodeError(name, "the image is larger than 2 GiB");
  }
  int width = 0, height = 0, channels = 0;
  const int size = static_cast<int>(bytes.size());
  if (stbi_info_from_memory(bytes.data(), size, &width, &height, &channels) == 0) {
    return DecodeError(name,
                       std::string("cannot decode the image (") + stbi_failure_reason() + ")");
  }
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    return DecodeError(name, "the image is " + std::to_string(width) + " x " +
                                 std::to_string(height) + " texels (at most " +
                                 std::to_string(kMaxSide) + " a side)");
  }
  stbi_uc* pixels = stbi_load_from_memory(bytes.data(), size, &width, &height, &channels, 4);
  if (pixels == nullptr) {
    return DecodeError(name,
                       std::string("cannot decode the image (") + stbi_failure_reason() + ")");
  }
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  std::memcpy(image.pixels.data(), pixels, image.pixels.size());
  stbi_image_free(pixels);
  return image;
}

std::string GltfImageType(std::span<const uint8_t> bytes) {
  if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' &&
      bytes[3] == 'G') {
    return "image/png";
  }
  if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) {
    return "image/jpeg";
  }
  return "";
}

}  // namespace marionette::image
