// Dragging an IK handle: the handle's target follows the mouse in the view plane at the depth
// where the drag began, and inverse kinematics bends the chain (edit::Editor's IK drag, one undo
// step).
#pragma once

#include <optional>

#include "app/tools/item_drag.h"
#include "core/edit/editor.h"
#include "core/ik/ik_result.h"
#include "core/view/orbit_camera.h"

namespace marionette::app {

class IkDragTool {
 public:
  // Starts dragging the handle on `bone`, whose tip is `anchor` (posed space), from viewport
  // pixel (x, y); false when the editor refuses (another drag is open).
  bool Begin(edit::Editor& editor, int bone, const Vec3& anchor, double x, double y);
  // The mouse at (x, y) in a `width` by `height` view: the new target, solved; nothing after a
  // cancel (Hold).
  std::optional<ik::IkResult> Update(edit::Editor& editor, const view::OrbitCamera& camera,
                                     double x, double y, double width, double height);
  bool Hold(edit::Editor& editor, bool cancel) { return drag_.Hold(editor, cancel); }
  void End(edit::Editor& editor) { drag_.End(editor); }
  bool active() const { return drag_.open(); }
  int bone() const { return bone_; }

 private:
  ItemDrag drag_;
  int bone_ = -1;
  Vec3 anchor_ = Vec3::Zero();  // the handle's tip when the drag began, posed space
  double press_x_ = 0, press_y_ = 0;
};

}  // namespace marionette::app
