// Where the UI's draw data of this frame differs from the last presented frame's, as a few
// rectangles, so that a software rasteriser redraws those and keeps the rest of the last frame's
// pixels (partial_redraw.h).
//
// The draw data is compared triangle by triangle, list by list (each Dear ImGui window draws one
// list): a triangle is its clip rectangle, its texture and its three vertices (position, texture
// coordinate, colour). Where a list keeps its triangle count, the triangles that differ are
// damaged, in both frames; where the count changed, everything between the lists' common start
// and common end is. A damaged triangle covers its bounds clipped to its clip rectangle.
#pragma once

#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "app/ui/damage_rect.h"

namespace marionette::app {

// One triangle as the UI draws it.
struct DrawnTriangle {
  ImVec4 clip;  // display coordinates: x0, y0, x1, y1
  ImTextureID texture = nullptr;
  ImDrawVert v[3];
};

// The triangles of one draw list in draw order, and the name of the window that owns it.
struct DrawnList {
  std::string owner;
  std::vector<DrawnTriangle> triangles;
  bool has_callback = false;  // a user callback draws what the triangles do not say
};
using DrawnUi = std::vector<DrawnList>;

// The triangles of every list of `data`, in draw order.
DrawnUi SnapshotDrawData(const ImDrawData& data);

// Rectangles (at most max_rects, nearby ones merged) covering every pixel where `before` and
// `after` draw differently. nullopt when the whole screen must be redrawn: the lists differ in
// number or in owner (a window opened, closed or moved in front of another), or a list has a
// callback.
std::optional<std::vector<DamageRect>> UiDamage(const DrawnUi& before, const DrawnUi& after,
                                                int max_rects = 8);

}  // namespace marionette::app
