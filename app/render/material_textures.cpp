#include "app/render/material_textures.h"

#include <algorithm>

namespace marionette::render {
namespace {

// A 2D texture of `image` (top row first, so glTF's texture coordinates sample it as they are):
// sRGB texels decoded to linear by the sampler, trilinear, repeating as glTF's default sampler.
GLuint Upload(const image::RgbaImage& image) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, image.width, image.height, 0, GL_RGBA,
               GL_UNSIGNED_BYTE, image.pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  return name;
}

}  // namespace

MaterialTextures::MaterialTextures(
    const std::vector<std::shared_ptr<const rig::Texture>>& textures) {
  GLint largest = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &largest);
  for (const std::shared_ptr<const rig::Texture>& texture : textures) {
    const bool fits = texture != nullptr && !texture->image.empty() &&
                      texture->image.width <= largest && texture->image.height <= largest;
    names_.push_back(fits ? Upload(texture->image) : 0);
  }
}

MaterialTextures::~MaterialTextures() {
  for (GLuint name : names_) {
    if (name != 0) glDeleteTextures(1, &name);
  }
}

int MaterialTextures::uploaded() const {
  return static_cast<int>(
      std::count_if(names_.begin(), names_.end(), [](GLuint n) { return n != 0; }));
}

}  // namespace marionette::render
