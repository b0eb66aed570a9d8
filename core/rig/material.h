// Material and Texture: how a mesh's triangles are coloured (glTF's metallic-roughness base colour;
// FBX's diffuse colour and texture). Only the base colour is kept: the viewport shades with its
// own lights.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/base/math_types.h"
#include "core/image/rgba_image.h"

namespace marionette::rig {

// An image a material samples: the bytes as the file holds them (written back on export as
// they came) and the pixels decoded from them (empty when they could not be decoded: the
// material is then drawn without it, and the import warned).
struct Texture {
  std::string name;       // the image's name or file name, "" when it has none
  std::string mime_type;  // "image/png" or "image/jpeg" by the bytes' signature, else ""
  std::vector<uint8_t> encoded;
  image::RgbaImage image;
};

struct Material {
  std::string name;
  // Linear RGBA multiplier of the texture (or the colour where there is none), as glTF's
  // baseColorFactor.
  Eigen::Vector4d base_color = Eigen::Vector4d::Ones();
  int texture = -1;  // index into Rig::textures, −1 for none
};

}  // namespace marionette::rig
