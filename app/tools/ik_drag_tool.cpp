#include "app/tools/ik_drag_tool.h"

namespace marionette::app {

bool IkDragTool::Begin(edit::Editor& editor, int bone, const Vec3& anchor, double x, double y) {
  if (!drag_.Begin(editor, [&] { editor.BeginIkDrag(bone); })) return false;
  bone_ = bone;
  anchor_ = anchor;
  press_x_ = x;
  press_y_ = y;
  return true;
}

std::optional<ik::IkResult> IkDragTool::Update(edit::Editor& editor,
                                               const view::OrbitCamera& camera, double x, double y,
                                               double width, double height) {
  if (!drag_.open()) return std::nullopt;
  const Vec3 grab = camera.DragOnViewPlane(anchor_, press_x_, press_y_, width, height);
  const Vec3 now = camera.DragOnViewPlane(anchor_, x, y, width, height);
  return editor.UpdateIkDrag(anchor_ + (now - grab));
}

}  // namespace marionette::app
