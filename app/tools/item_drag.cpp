#include "app/tools/item_drag.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/ui/key_queue.h"

namespace marionette::app {

bool ItemDrag::Begin(edit::Editor& editor, const std::function<void()>& begin) {
  if (editor.dragging()) return false;
  begin();
  phase_ = editor.dragging() ? Phase::kOpen : Phase::kIdle;
  return open();
}

bool ItemDrag::Hold(edit::Editor& editor, bool cancel) {
  if (phase_ != Phase::kOpen) return false;
  if (!editor.dragging()) {  // closed elsewhere
    phase_ = Phase::kCancelled;
    return false;
  }
  if (cancel) {
    editor.CancelDrag();
    phase_ = Phase::kCancelled;
    return false;
  }
  return true;
}

void ItemDrag::End(edit::Editor& editor) {
  if (phase_ == Phase::kOpen && editor.dragging()) editor.CommitDrag();
  phase_ = Phase::kIdle;
}

bool DragCancelPressed() {
  return PressedThisFrame(GLFW_KEY_ESCAPE) || ImGui::IsMouseClicked(ImGuiMouseButton_Right);
}

}  // namespace marionette::app
