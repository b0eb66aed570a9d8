#include "app/render/screen_rect.h"

#include <algorithm>
#include <cmath>

namespace marionette::render {

PixelRect Union(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const int x1 = std::max(a.x + a.width, b.x + b.width);
  const int y1 = std::max(a.y + a.height, b.y + b.height);
  return PixelRect{x0, y0, x1 - x0, y1 - y0};
}

PixelRect Intersection(const PixelRect& a, const PixelRect& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.width, b.x + b.width);
  const int y1 = std::min(a.y + a.height, b.y + b.height);
  if (x1 <= x0 || y1 <= y0) return PixelRect{};
  return PixelRect{x0, y0, x1 - x0, y1 - y0};
}

std::optional<PixelRect> ProjectBox(const Eigen::AlignedBox3d& box,
                                    const Eigen::Matrix4d& view_projection, const PixelRect& area,
                                    int margin) {
  if (box.isEmpty()) return PixelRect{};
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
    const Eigen::Vector4d clip = view_projection * p.homogeneous();
    if (!(clip.w() > 0)) return std::nullopt;
    // Normalised device coordinates [-1, 1] to the area's pixels.
    const double px = area.x + (clip.x() / clip.w() + 1) * 0.5 * area.width;
    const double py = area.y + (clip.y() / clip.w() + 1) * 0.5 * area.height;
    x0 = std::min(x0, px);
    x1 = std::max(x1, px);
    y0 = std::min(y0, py);
    y1 = std::max(y1, py);
  }
  // Far outside the area (or not finite): the whole area, before the int conversion.
  const double limit = 1e6;
  if (!(std::abs(x0) < limit && std::abs(x1) < limit && std::abs(y0) < limit &&
        std::abs(y1) < limit)) {
    return area;
  }
  const PixelRect covered{static_cast<int>(std::floor(x0)) - margin,
                          static_cast<int>(std::floor(y0)) - margin,
                          static_cast<int>(std::ceil(x1) - std::floor(x0)) + 2 * margin,
                          static_cast<int>(std::ceil(y1) - std::floor(y0)) + 2 * margin};
  return Intersection(covered, area);
}

}  // namespace marionette::render
