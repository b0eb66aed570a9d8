// Dragging a bone: once the mouse has moved 3 pixels from the press, the bone turns about its
// joint with a virtual trackball centred on the joint (edit::Editor's rotate, one undo step).
#pragma once

#include "app/tools/item_drag.h"
#include "core/base/math_types.h"
#include "core/edit/editor.h"
#include "core/view/orbit_camera.h"

namespace marionette::app {

class BoneDragTool {
 public:
  // The left button went down on `bone` at viewport pixel (x, y).
  void Press(int bone, double x, double y);
  // The mouse at (x, y) in a `width` by `height` view while held: starts the rotate past the
  // threshold, then turns the bone.
  void Update(edit::Editor& editor, const view::OrbitCamera& camera, double x, double y,
              double width, double height);
  // While the rotate runs: false after a cancel (the bone is back as before the press).
  bool Hold(edit::Editor& editor, bool cancel);
  void End(edit::Editor& editor);
  bool pressed() const { return bone_ >= 0; }

 private:
  void Rotate(edit::Editor& editor, const view::OrbitCamera& camera, double x, double y,
              double width, double height);

  ItemDrag drag_;
  int bone_ = -1;  // pressed on; −1 when not pressed
  double press_x_ = 0, press_y_ = 0;
  Mat3 parent_frame_ = Mat3::Identity();  // rotation of T_parent · rest_T when the rotate began
  Vec3 start_angles_ = Vec3::Zero();      // the bone's xzx degrees then
  Vec3 joint_ = Vec3::Zero();             // the joint, posed space
};

}  // namespace marionette::app
