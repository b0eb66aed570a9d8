// Rotating the active bone about its joint (its posed tail) in the viewport, as in Blender:
//
//   R                 modal rotate about the view axis, following the mouse round the joint
//     R again         free trackball; R once more back to the view axis
//     X / Y / Z       world axis; the same letter again: the bone's local axis; a third time: view
//     digits - .      an exact angle in degrees about the axis (Backspace edits it; the mouse
//                     is ignored until it is cleared)
//     Enter / click   confirm          Esc / right click   cancel (the exact pose comes back)
//   rings             three rings about the joint, one per local axis (X red, Y green, Z blue),
//                     80 px on screen: a left drag on one turns the bone about that axis
//
// The bone's local axes are the columns of its posed frame F · R (constrained_rotation.h): x
// along the bone, as when the rotate began. Each confirmed rotate is one undo step through the
// edit::Editor's rotate drag (which clamps to the bone's limits, and auto-keys on commit); a
// rotation held at a limit is said in the hint and drawn in the warning colour. ImGui-free: the
// viewport passes each frame's input in. Pixels are viewport pixels (top-left origin, y down).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/render/scene_renderer.h"
#include "app/tools/item_drag.h"
#include "app/ui/key_queue.h"
#include "core/edit/editor.h"
#include "core/view/constrained_rotation.h"
#include "core/view/orbit_camera.h"
#include "core/view/rotation_rings.h"
#include "core/view/typed_number.h"

namespace marionette::app {

// The viewport the tool works in.
struct RotateView {
  const view::OrbitCamera* camera = nullptr;
  double width = 1, height = 1;  // viewport pixels
};

// One frame of input.
struct RotateInput {
  double x = 0, y = 0;  // the mouse, viewport pixels
  bool left_clicked = false, right_clicked = false, left_down = false;
  std::vector<KeyPress> keys;  // this frame's key presses, oldest first
};

// Where a ring of the active bone is on screen, for tests that drive the window.
struct RingOnScreen {
  int axis = 0;                   // 0 = local X, 1 = Y, 2 = Z
  double grab_x = 0, grab_y = 0;  // a point of the ring clear of the others, viewport pixels
                                  // (window pixels from Viewport::RingsOnScreen)
  bool grabbable = false;         // false when no part of its front half is in front of the camera
};

class RotateTool {
 public:
  static constexpr double kRingRadiusPixels = 80;
  static constexpr double kRingPickPixels = 6;

  bool active() const { return session_.has_value(); }
  bool modal() const { return active() && session_->modal; }

  // R with the mouse at (x, y) over the viewport: the modal rotate of the active bone. Refused
  // (false) without an active bone or while the editor has a drag open.
  bool BeginModal(edit::Editor& editor, double x, double y);
  // A left press at (x, y): starts dragging the ring under it when the idle rings are shown and
  // the press is on one; returns whether it did.
  bool BeginRingDrag(edit::Editor& editor, const RotateView& view, double x, double y);
  // One frame while active: the keys in order, then the mouse; confirms (Enter, a click, a
  // released ring) with this frame's angle, or cancels.
  void Update(edit::Editor& editor, const RotateView& view, const RotateInput& input);

  // The idle rings of the active bone: none without one, while the editor has a drag open, or
  // while this tool runs.
  std::vector<view::Ring> IdleRings(const edit::Editor& editor, const RotateView& view) const;
  std::vector<RingOnScreen> RingsOnScreen(const edit::Editor& editor, const RotateView& view) const;
  // The idle rings (when `show_idle`), or while running the ring or axis in use, into
  // frame->gizmo.
  void AddDrawings(const edit::Editor& editor, const RotateView& view, bool show_idle,
                   render::SceneFrame* frame) const;

  // While running: "Rotate hand.L: 35.0° about local X  (X/Y/Z axis, ...)", i.e. the Status
  // "Rotate hand.L: 35.0° about local X" (", at limit (theta1 twist at 20.0°)" when held) and
  // the KeyHelp in brackets; "" when idle. A typed angle shows as typed, "30|°".
  std::string Hint(const edit::Editor& editor) const;
  std::string Status(const edit::Editor& editor) const;
  std::string KeyHelp() const;
  // While running: the angle about the axis (trackball: the turn's angle), degrees; whether the
  // bone's limits hold it back; the axis' name (view::ConstraintName).
  double degrees() const { return active() ? session_->degrees : 0; }
  bool at_limit() const { return active() && !session_->held.empty(); }
  std::string axis_name() const;
  // The joint being rotated, world space (only while running).
  Vec3 joint() const { return active() ? session_->start.joint : Vec3::Zero(); }

 private:
  struct Session {
    bool modal = false;  // the R key (else a ring drag)
    int bone = -1;
    view::BoneRotationStart start;
    view::RotateConstraint constraint;
    double start_x = 0, start_y = 0;  // the mouse when it began
    double last_x = 0, last_y = 0;    // the mouse last frame
    double sweep = 0;                 // degrees the mouse went round the joint, counter-clockwise
    view::TypedNumber typed;          // the exact angle being typed
    Vec3 requested = Vec3::Zero();    // xzx degrees asked for last, before the limits
    double degrees = 0;
    std::string held;          // the channels held at a limit, e.g. "theta1 twist at 100.0°"
    Vec3 grab = Vec3::Zero();  // ring drag: the point of the ring grabbed, world space
  };

  enum class KeyResult { kGoOn, kConfirm, kCancel };
  void Begin(edit::Editor& editor, int bone, double x, double y);
  // Changes the axis or the typed angle; Enter asks to confirm, Esc to cancel.
  KeyResult HandleKey(const KeyPress& key);
  void FollowMouse(const RotateView& view, double x, double y);
  void Apply(edit::Editor& editor, const RotateView& view, double x, double y);
  void Confirm(edit::Editor& editor);
  void Cancel(edit::Editor& editor);
  // The unit world axis of the running rotate (not the trackball).
  Vec3 Axis(const RotateView& view) const;

  std::optional<Session> session_;
  ItemDrag drag_;  // the editor's rotate drag of the session
};

}  // namespace marionette::app
