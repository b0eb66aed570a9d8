#include "app/ui/flat_fill.h"

#include <algorithm>

namespace marionette::app {
namespace {

void Fill(ImDrawList* draw, float x0, float y0, float x1, float y1, ImU32 color) {
  if (x1 > x0 && y1 > y0) draw->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), color);
}

}  // namespace

ImU32 OpaqueOver(ImU32 base, ImU32 tint) {
  const unsigned alpha = (tint >> IM_COL32_A_SHIFT) & 0xFFU;
  ImU32 out = IM_COL32_A_MASK;
  for (const unsigned shift : {IM_COL32_R_SHIFT, IM_COL32_G_SHIFT, IM_COL32_B_SHIFT}) {
    const unsigned b = (base >> shift) & 0xFFU, t = (tint >> shift) & 0xFFU;
    out |= ((b * (255 - alpha) + t * alpha + 127) / 255) << shift;
  }
  return out;
}

void FillWithSpan(ImDrawList* draw, const ImVec2& min, const ImVec2& max, float x0, float x1,
                  ImU32 outside, ImU32 inside) {
  const float a = std::clamp(x0, min.x, max.x), b = std::clamp(x1, min.x, max.x);
  if (b <= a) {
    Fill(draw, min.x, min.y, max.x, max.y, outside);
    return;
  }
  Fill(draw, min.x, min.y, a, max.y, outside);
  Fill(draw, a, min.y, b, max.y, inside);
  Fill(draw, b, min.y, max.x, max.y, outside);
}

}  // namespace marionette::app
