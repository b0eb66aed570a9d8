// The base-colour textures of a rig's materials on the GPU: each decoded image (rig::Texture)
// as an sRGB texture with mipmaps, sampled by shaders/surface.frag. Needs a current OpenGL 3.3
// core context.
#pragma once

#include <glad/gl.h>

#include <memory>
#include <vector>

#include "core/rig/material.h"

namespace marionette::render {

class MaterialTextures {
 public:
  // Uploads every texture that has pixels and fits GL_MAX_TEXTURE_SIZE (an undecodable one has
  // none and gets no texture: its material is drawn plain).
  explicit MaterialTextures(const std::vector<std::shared_ptr<const rig::Texture>>& textures);
  ~MaterialTextures();
  MaterialTextures(const MaterialTextures&) = delete;
  MaterialTextures& operator=(const MaterialTextures&) = delete;

  // The GL texture of rig texture `i` (an index into Rig::textures), 0 when it has none.
  GLuint texture(int i) const {
    return i >= 0 && static_cast<size_t>(i) < names_.size() ? names_[static_cast<size_t>(i)] : 0;
  }
  // How many textures were uploaded.
  int uploaded() const;

 private:
  std::vector<GLuint> names_;  // per rig texture, 0 for none
};

}  // namespace marionette::render
