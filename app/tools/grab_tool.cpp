#include "app/tools/grab_tool.h"

#include <GLFW/glfw3.h>

#include <cstdio>

namespace marionette::app {

bool GrabTool::Begin(edit::Editor& editor, double x, double y) {
  const int bone = editor.selection().active_bone();
  if (bone < 0 || editor.dragging() || active()) return false;
  const rig::Bone& b = editor.document().rig().skeleton.bone(bone);
  if (!editor.CanTranslate(bone)) {
    refusal_ = b.name + " has no translation track: only a bone its file moves can be moved; R " +
               "rotates it";
    return false;
  }
  refusal_.clear();
  const Vec3 anchor =
      editor.CurrentTransforms()[static_cast<size_t>(bone)] * b.rest_T.translation();
  if (!drag_.Begin(editor, [&] { editor.BeginTranslate(bone); })) return false;
  session_ = Session{bone, anchor, x, y};
  return true;
}

void GrabTool::Update(edit::Editor& editor, const RotateView& view, const RotateInput& input) {
  if (!active()) return;
  if (!drag_.Hold(editor, false)) {  // closed elsewhere
    session_.reset();
    return;
  }
  Session& s = *session_;
  bool confirm = input.left_clicked, cancel = input.right_clicked;
  for (const KeyPress& key : input.keys) {
    if (key.key == GLFW_KEY_ESCAPE) cancel = true;
    if (key.key == GLFW_KEY_ENTER || key.key == GLFW_KEY_KP_ENTER) confirm = true;
    if (key.key >= GLFW_KEY_X && key.key <= GLFW_KEY_Z && !key.repeat && !key.ctrl && !key.alt) {
      const int axis = key.key - GLFW_KEY_X;
      s.axis = s.axis == axis ? -1 : axis;
    }
  }
  if (cancel) {
    drag_.Hold(editor, true);
    session_.reset();
    return;
  }
  const view::OrbitCamera& camera = *view.camera;
  const Vec3 grab = camera.DragOnViewPlane(s.anchor, s.start_x, s.start_y, view.width, view.height);
  const Vec3 now = camera.DragOnViewPlane(s.anchor, input.x, input.y, view.width, view.height);
  s.offset = now - grab;
  if (s.axis >= 0) s.offset = Vec3::Unit(s.axis) * s.offset[s.axis];
  editor.UpdateTranslate(s.offset);
  if (confirm) {
    drag_.End(editor);
    session_.reset();
  }
}

std::string GrabTool::Hint(const edit::Editor& editor) const {
  if (!active()) return "";
  const Vec3& d = session_->offset;
  char text[160];
  std::snprintf(text, sizeof text, "Move %s: (%.4g, %.4g, %.4g)%s",
                editor.document().rig().skeleton.bone(session_->bone).name.c_str(), d.x(), d.y(),
                d.z(),
                session_->axis < 0    ? ""
                : session_->axis == 0 ? " along X"
                : session_->axis == 1 ? " along Y"
                                      : " along Z");
  return std::string(text) + "  (X/Y/Z axis, Enter or click confirm, Esc cancel)";
}

}  // namespace marionette::app
