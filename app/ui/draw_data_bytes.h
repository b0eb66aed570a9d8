// The bytes of everything Dear ImGui's draw data draws: two frames with the same bytes draw the
// same pixels with the same font atlas and textures. The editor compares them to skip frames
// that would draw what is already on screen.
#pragma once

#include <imgui.h>

#include <string>

namespace marionette::app {

// Appends the display rectangle and scale, and every draw list's vertices, indices and commands
// (clip rectangle, texture, offsets, count, callback) to *bytes.
void AppendDrawDataBytes(const ImDrawData& data, std::string* bytes);

}  // namespace marionette::app
