// Picking in the viewport: what a left press lands on (an IK handle first, then a bone), and
// the selection a click makes (Blender's rules).
#pragma once

#include "core/base/math_types.h"
#include "core/edit/editor.h"
#include "core/view/orbit_camera.h"

namespace marionette::app {

struct PickHit {
  enum class Kind { kNothing, kHandle, kBone };
  Kind kind = Kind::kNothing;
  int bone = -1;              // the handle's bone, or the bone
  Vec3 point = Vec3::Zero();  // a handle: its tip, posed space
};

// Within 10 pixels of an IK handle's tip, else 6 of a bone's segment, at viewport pixel (x, y)
// of a `width` by `height` view.
PickHit PickAt(const edit::Editor& editor, const view::OrbitCamera& camera, double x, double y,
               double width, double height);

// A click on `bone` (−1: empty space) changes the selection: it becomes the only selected bone,
// or with Shift is added (made active) or, when it is already active, removed; empty space
// clears the selection unless Shift is held. Returns whether `bone` is selected and active after
// (a drag may then rotate it).
bool SelectByClick(edit::Editor& editor, int bone, bool shift);

}  // namespace marionette::app
