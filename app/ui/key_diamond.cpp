#include "app/ui/key_diamond.h"

namespace marionette::app {
namespace {

constexpr ImU32 kOutlineColor = IM_COL32(20, 20, 20, 255);

}  // namespace

void DrawKeyDiamond(ImDrawList* draw_list, const ImVec2& center, float radius, ImU32 fill) {
  const ImVec2 left(center.x - radius, center.y), right(center.x + radius, center.y);
  const ImVec2 top(center.x, center.y - radius), bottom(center.x, center.y + radius);
  draw_list->AddQuadFilled(top, right, bottom, left, fill);
  draw_list->AddQuad(top, right, bottom, left, kOutlineColor);
}

}  // namespace marionette::app
