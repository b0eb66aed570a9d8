// Whether the OpenGL renderer is a software rasteriser (Mesa llvmpipe, softpipe, swrast): there the
// editor redraws frames in part (app/ui/partial_redraw.h) and flushes the mesh in parts
// (SkinnedMeshGpu::set_flush_interval), both for nothing on a GPU.
#pragma once

#include <string_view>

namespace marionette::render {

// renderer: glGetString(GL_RENDERER) (null: unknown, not software).
inline bool IsSoftwareRenderer(const char* renderer) {
  if (renderer == nullptr) return false;
  const std::string_view name(renderer);
  for (const std::string_view software : {"llvmpipe", "softpipe", "swrast"}) {
    if (name.find(software) != std::string_view::npos) return true;
  }
  return false;
}

}  // namespace marionette::render
