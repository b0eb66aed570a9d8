#include "app/ui/selection_box.h"

#include <imgui.h>

#include <algorithm>

namespace marionette::app {

void DrawSelectionBox(const view::ScreenRect& box) {
  constexpr ImU32 kFillColor = IM_COL32(90, 150, 255, 40);
  constexpr ImU32 kEdgeColor = IM_COL32(90, 150, 255, 200);
  const ImVec2 a(static_cast<float>(std::min(box.a.x, box.b.x)),
                 static_cast<float>(std::min(box.a.y, box.b.y)));
  const ImVec2 b(static_cast<float>(std::max(box.a.x, box.b.x)),
                 static_cast<float>(std::max(box.a.y, box.b.y)));
  ImGui::GetWindowDrawList()->AddRectFilled(a, b, kFillColor);
  ImGui::GetWindowDrawList()->AddRect(a, b, kEdgeColor);
}

}  // namespace marionette::app
