// The bytes of everything a SceneFrame draws: two frames with the same bytes draw the same pixels
// with the same renderer (SceneRenderer draws from these fields alone). The editor compares them
// to skip frames that would draw what is already on screen.
#pragma once

#include <string>

#include "app/render/scene_renderer.h"

namespace marionette::render {

// Appends every field of `frame` (vectors with their lengths) to *bytes.
void AppendSceneFrameBytes(const SceneFrame& frame, std::string* bytes);

}  // namespace marionette::render
