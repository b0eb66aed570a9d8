// The GLSL sources under shaders/, embedded into the binary at build time (embed_shaders.cmake).
#pragma once

#include <string_view>

namespace marionette::shaders {

// The text of shaders/<file_name> (e.g. "skin.vert") as it was at build time; empty when there is
// no such shader.
std::string_view ShaderSource(std::string_view file_name);

}  // namespace marionette::shaders
