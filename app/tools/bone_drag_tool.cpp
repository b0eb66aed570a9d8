#include "app/tools/bone_drag_tool.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/kinematics/world_rotation_to_angles.h"
#include "core/view/trackball.h"

namespace marionette::app {
namespace {

constexpr double kDragThresholdPixels = 3;
constexpr double kTrackballShare = 0.35;  // trackball radius, of the view's smaller side

}  // namespace

void BoneDragTool::Press(int bone, double x, double y) {
  bone_ = bone;
  press_x_ = x;
  press_y_ = y;
}

void BoneDragTool::Update(edit::Editor& editor, const view::OrbitCamera& camera, double x, double y,
                          double width, double height) {
  if (bone_ < 0) return;
  if (drag_.open()) {
    Rotate(editor, camera, x, y, width, height);
    return;
  }
  if (drag_.phase() != ItemDrag::Phase::kIdle) return;  // cancelled: nothing until release
  if (std::hypot(x - press_x_, y - press_y_) < kDragThresholdPixels) return;
  const rig::Bone& bone = editor.document().rig().skeleton.bone(bone_);
  const AffineList transforms = editor.CurrentTransforms();
  const Affine parent =
      bone.parent < 0 ? Affine::Identity() : transforms[static_cast<size_t>(bone.parent)];
  parent_frame_ = (parent * bone.rest_T).linear();
  start_angles_ = editor.CurrentPose()[static_cast<size_t>(bone_)];
  joint_ = parent * bone.rest_T.translation();
  if (drag_.Begin(editor, [&] { editor.BeginRotate(bone_); })) {
    Rotate(editor, camera, x, y, width, height);
  }
}

void BoneDragTool::Rotate(edit::Editor& editor, const view::OrbitCamera& camera, double x, double y,
                          double width, double height) {
  const std::optional<Eigen::Vector3d> centre = camera.WorldToScreen(joint_, width, height);
  const double cx = centre ? (*centre)[0] : width / 2, cy = centre ? (*centre)[1] : height / 2;
  const double radius = kTrackballShare * std::min(width, height);
  const Mat3 world = view::TrackballRotation(press_x_, press_y_, x, y, cx, cy, radius, camera);
  // The world rotation W about the joint, as a new local rotation: R' = Fᵀ W F R.
  editor.UpdateRotate(
      kinematics::AnglesAfterWorldRotation(parent_frame_, start_angles_, world, start_angles_));
}

bool BoneDragTool::Hold(edit::Editor& editor, bool cancel) {
  if (!drag_.open()) return !cancel;  // pressed, not yet rotating: a cancel ends the press
  return drag_.Hold(editor, cancel);
}

void BoneDragTool::End(edit::Editor& editor) {
  drag_.End(editor);
  bone_ = -1;
}

}  // namespace marionette::app
