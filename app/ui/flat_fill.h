// Opaque fills drawn once per pixel. A software rasteriser (Mesa llvmpipe) pays for every layer
// of blended rectangles, so backgrounds with bands and tints are cut into pieces that do not
// overlap, each pre-blended to the opaque colour the layers would have given.
// Coordinates are screen pixels (Dear ImGui's, top-left origin); colours are ImU32 RGBA.
#pragma once

#include <imgui.h>

namespace marionette::app {

// `tint` (straight alpha) over the opaque `base`, rounded to 8 bits; the result is opaque.
ImU32 OpaqueOver(ImU32 base, ImU32 tint);

// Fills [min, max] with `outside`, except the columns [x0, x1) clipped to it, filled with
// `inside`; each pixel once.
void FillWithSpan(ImDrawList* draw, const ImVec2& min, const ImVec2& max, float x0, float x1,
                  ImU32 outside, ImU32 inside);

}  // namespace marionette::app
