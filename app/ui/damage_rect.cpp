#include "app/ui/damage_rect.h"

#include <algorithm>
#include <cmath>

namespace marionette::app {

DamageRect Union(const DamageRect& a, const DamageRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return DamageRect{std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1),
                    std::max(a.y1, b.y1)};
}

DamageRect Intersection(const DamageRect& a, const DamageRect& b) {
  const DamageRect r{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
                     std::min(a.y1, b.y1)};
  return r.empty() ? DamageRect{} : r;
}

std::vector<DamageRect> Subtract(const DamageRect& r, const DamageRect& hole) {
  const DamageRect cut = Intersection(r, hole);
  if (cut.empty()) return r.empty() ? std::vector<DamageRect>{} : std::vector<DamageRect>{r};
  std::vector<DamageRect> pieces;
  const DamageRect candidates[4] = {
      {r.x0, r.y0, r.x1, cut.y0},      // above
      {r.x0, cut.y1, r.x1, r.y1},      // below
      {r.x0, cut.y0, cut.x0, cut.y1},  // left
      {cut.x1, cut.y0, r.x1, cut.y1},  // right
  };
  for (const DamageRect& piece : candidates) {
    if (!piece.empty()) pieces.push_back(piece);
  }
  return pieces;
}

render::PixelRect ToFramebuffer(const DamageRect& r, double scale, int height) {
  if (r.empty()) return render::PixelRect{};
  const int x0 = static_cast<int>(std::floor(r.x0 * scale));
  const int x1 = static_cast<int>(std::ceil(r.x1 * scale));
  const int top = static_cast<int>(std::floor(r.y0 * scale));
  const int bottom = static_cast<int>(std::ceil(r.y1 * scale));
  return render::PixelRect{x0, height - bottom, x1 - x0, bottom - top};
}

DamageRect ToDisplay(const render::PixelRect& r, double scale, int height) {
  if (r.empty()) return DamageRect{};
  return DamageRect{static_cast<float>(std::floor(r.x / scale)),
                    static_cast<float>(std::floor((height - r.y - r.height) / scale)),
                    static_cast<float>(std::ceil((r.x + r.width) / scale)),
                    static_cast<float>(std::ceil((height - r.y) / scale))};
}

render::PixelRect BackendScissor(const ImVec4& clip, const ImVec2& offset, const ImVec2& scale,
                                 int height) {
  const ImVec2 min((clip.x - offset.x) * scale.x, (clip.y - offset.y) * scale.y);
  const ImVec2 max((clip.z - offset.x) * scale.x, (clip.w - offset.y) * scale.y);
  if (max.x <= min.x || max.y <= min.y) return render::PixelRect{};
  return render::PixelRect{static_cast<int>(min.x), static_cast<int>(height - max.y),
                           static_cast<int>(max.x - min.x), static_cast<int>(max.y - min.y)};
}

ImVec4 CutClipRect(const ImVec4& clip, const render::PixelRect& within, const ImVec2& offset,
                   const ImVec2& scale, int height) {
  // Cut to x, y ≥ 0 as well: the backend's truncation of a negative edge rounds it towards 0.
  const render::PixelRect nonnegative{0, 0, 1 << 30, 1 << 30};
  const render::PixelRect s = render::Intersection(
      render::Intersection(BackendScissor(clip, offset, scale, height), within), nonnegative);
  if (s.empty()) return ImVec4(0, 0, 0, 0);
  // Edges a quarter pixel inside the wanted ones, so the backend's truncations give them exactly.
  const float min_x = s.x + 0.25F, max_x = s.x + s.width + 0.75F;
  const float max_y = height - s.y - 0.25F, min_y = max_y - s.height - 0.5F;
  return ImVec4(min_x / scale.x + offset.x, min_y / scale.y + offset.y, max_x / scale.x + offset.x,
                max_y / scale.y + offset.y);
}

}  // namespace marionette::app
