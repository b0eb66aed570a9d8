#include "app/tools/breakdown_tool.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>

#include "app/tools/item_drag.h"
#include "app/ui/key_queue.h"
#include "core/edit/breakdown_pose.h"

namespace marionette::app {

void BreakdownTool::Start(edit::Editor& editor, const ImVec2& mouse) {
  if (editor.dragging()) return;
  editor.BeginBreakdown();
  active_ = true;
  e_held_ = true;
  moved_ = false;
  start_ = mouse;
  factor_ = 0.5;
  editor.UpdateBreakdown(factor_);
}

void BreakdownTool::Frame(edit::Editor& editor) {
  if (!active_) return;
  if (!editor.breakdown_open()) {  // closed elsewhere
    Close();
    return;
  }
  if (DragCancelPressed()) {
    editor.CancelDrag();
    Close();
    return;
  }
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  moved_ |= std::abs(mouse.x - start_.x) > 2.0F;
  factor_ = edit::ClampBreakdownFactor(0.5 + (mouse.x - start_.x) / kBreakdownPixels);
  editor.UpdateBreakdown(factor_);
  const bool e_down = ImGui::IsKeyDown(GLFW_KEY_E);
  const bool released_after_drag = e_held_ && !e_down && moved_;
  e_held_ &= e_down;
  if (ImGui::IsMouseClicked(0) || PressedThisFrame(GLFW_KEY_ENTER) ||
      PressedThisFrame(GLFW_KEY_KP_ENTER) || released_after_drag) {
    editor.CommitDrag();
    Close();
  }
}

std::string BreakdownTool::Hint() const {
  char text[96];
  std::snprintf(text, sizeof(text), "Breakdown %.0f %%: click or Enter applies, Esc cancels",
                100 * factor_);
  return text;
}

void BreakdownTool::Close() { active_ = false; }

}  // namespace marionette::app
