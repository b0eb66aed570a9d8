// Rectangles of framebuffer pixels, and the one a posed-space box covers on screen: what a partial
// redraw of the 3D view (app/ui/partial_redraw.h) redraws when only its bones and mesh moved.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace marionette::render {

// Framebuffer pixels [x, x + width) × [y, y + height), y up from the bottom row (glScissor's).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const PixelRect&) const = default;
};

// The smallest rectangle holding both (an empty one adds nothing).
PixelRect Union(const PixelRect& a, const PixelRect& b);
// The pixels in both (empty when they do not meet).
PixelRect Intersection(const PixelRect& a, const PixelRect& b);

// The pixels of `area` that `box` (posed space, metres) can cover under `view_projection`
// (posed space -> clip space, drawn into `area`), grown by `margin` pixels each way and cut to the
// area; empty for an empty box. nullopt when a corner of the box lies at or behind the eye plane
// (clip w ≤ 0), where its projection is unbounded.
std::optional<PixelRect> ProjectBox(const Eigen::AlignedBox3d& box,
                                    const Eigen::Matrix4d& view_projection, const PixelRect& area,
                                    int margin);

}  // namespace marionette::render
