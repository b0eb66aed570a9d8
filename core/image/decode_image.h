// Decoding an encoded image (PNG, JPEG, BMP, TGA, ... : what stb_image reads) into RGBA pixels.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/image/rgba_image.h"

namespace marionette::image {

// The image `bytes` encode, expanded to 4 channels (grey → RGB, no alpha → 255). Errors name
// `name` (where the image comes from: "Fox.glb: images[0]") and stb_image's reason: "not a
// supported image format (unknown image type)", an empty image, or one over 16384 texels a side.
Result<RgbaImage> DecodeImage(std::span<const uint8_t> bytes, std::string_view name);

// The MIME type glTF allows that `bytes` are, by their signature: "image/png", "image/jpeg", or ""
// for any other (what the file says the image is does not count).
std::string GltfImageType(std::span<const uint8_t> bytes);

}  // namespace marionette::image
