// DamageRect: a rectangle of the window that a partial redraw redraws (partial_redraw.h), in Dear
// ImGui's display coordinates, and its geometry: union, intersection, difference, and the
// framebuffer pixels it stands for, with the clip rectangle that makes Dear ImGui's OpenGL backend
// draw exactly within them.
#pragma once

#include <imgui.h>

#include <vector>

#include "app/render/screen_rect.h"

namespace marionette::app {

// Display coordinates (window pixels, y down): [x0, x1) × [y0, y1), whole pixels.
struct DamageRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const DamageRect&) const = default;
};

// The smallest rectangle holding both (an empty one adds nothing).
DamageRect Union(const DamageRect& a, const DamageRect& b);
// The part in both (empty when they do not meet).
DamageRect Intersection(const DamageRect& a, const DamageRect& b);
// r less `hole`: at most four disjoint rectangles (above, below, left, right of the hole).
std::vector<DamageRect> Subtract(const DamageRect& r, const DamageRect& hole);

// The framebuffer pixels (y up) that r covers in a framebuffer of `height` rows with `scale`
// framebuffer pixels per display pixel (whole pixels covering it); and framebuffer pixels as
// display coordinates covering them.
render::PixelRect ToFramebuffer(const DamageRect& r, double scale, int height);
DamageRect ToDisplay(const render::PixelRect& r, double scale, int height);

// The scissor box Dear ImGui 1.86's OpenGL backend sets for a command's clip rectangle `clip`
// (display coordinates) with the draw data's clip offset (DisplayPos) and scale
// (FramebufferScale), in a framebuffer of `height` rows: it truncates, where damage rounds out.
render::PixelRect BackendScissor(const ImVec4& clip, const ImVec2& offset, const ImVec2& scale,
                                 int height);
// A clip rectangle for which the backend's scissor is BackendScissor(clip, ...) cut to `within`
// (framebuffer pixels), exactly; an empty one (skipped by the backend) when they do not meet.
ImVec4 CutClipRect(const ImVec4& clip, const render::PixelRect& within, const ImVec2& offset,
                   const ImVec2& scale, int height);

}  // namespace marionette::app
