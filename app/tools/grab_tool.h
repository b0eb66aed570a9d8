// Moving the active bone in the viewport with G, as in Blender:
//
//   G                 the bone's tail follows the mouse in the view plane at its depth
//     X / Y / Z       only along that world axis; the same letter again frees it
//     Enter / click   confirm          Esc / right click   cancel (the bone goes back)
//
// Only a bone with a translation track moves (edit::Editor::CanTranslate: imported motion that
// moves it, such as a character's hips); the lecture's bones are rotation-only, and G on one
// says so (Refusal) and does nothing. Each confirmed move is one undo step through the
// edit::Editor's translate drag (auto-keyed on commit when auto-key is on). ImGui-free: the
// viewport passes each frame's input in. Pixels are viewport pixels (top-left origin, y down).
#pragma once

#include <optional>
#include <string>

#include "app/tools/item_drag.h"
#include "app/tools/rotate_tool.h"
#include "core/edit/editor.h"
#include "core/view/orbit_camera.h"

namespace marionette::app {

class GrabTool {
 public:
  bool active() const { return session_.has_value(); }

  // G with the mouse at (x, y): begins moving the active bone. False without an active bone,
  // while the editor has a drag open, or when the bone cannot move (Refusal then says why).
  bool Begin(edit::Editor& editor, double x, double y);
  // One frame while active: the keys in order, then the mouse; confirms or cancels.
  void Update(edit::Editor& editor, const RotateView& view, const RotateInput& input);

  // While running: "Move b_Hip_01: (1.25, 0, -3.5)  (X/Y/Z axis, Enter or click confirm, Esc
  // cancel)", the offset in world units and "along Z" when constrained; "" when idle.
  std::string Hint(const edit::Editor& editor) const;
  // Why the last G did nothing ("" after one that began): "head has no translation track: only
  // a bone its file moves can be moved; R rotates it".
  const std::string& refusal() const { return refusal_; }
  // The world offset of the running move (zero when idle).
  Vec3 offset() const { return active() ? session_->offset : Vec3::Zero(); }

 private:
  struct Session {
    int bone = -1;
    Vec3 anchor = Vec3::Zero();       // the bone's tail when the move began, world space
    double start_x = 0, start_y = 0;  // the mouse when it began
    int axis = -1;                    // 0, 1, 2: constrained to world X, Y, Z; −1 free
    Vec3 offset = Vec3::Zero();
  };

  std::optional<Session> session_;
  ItemDrag drag_;
  std::string refusal_;
};

}  // namespace marionette::app
