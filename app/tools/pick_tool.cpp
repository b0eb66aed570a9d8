#include "app/tools/pick_tool.h"

#include <algorithm>
#include <vector>

#include "core/kinematics/transformed_tips.h"
#include "core/view/picking.h"

namespace marionette::app {
namespace {

constexpr double kHandlePickPixels = 10;
constexpr double kBonePickPixels = 6;

}  // namespace

PickHit PickAt(const edit::Editor& editor, const view::OrbitCamera& camera, double x, double y,
               double width, double height) {
  const rig::Skeleton& skeleton = editor.document().rig().skeleton;
  const frame::Frame posed = editor.CurrentFrame();
  std::vector<Vec3> handle_points;
  for (const rig::IkHandleSetup& handle : editor.document().state().handles) {
    handle_points.push_back(posed.tips[static_cast<size_t>(handle.bone)]);
  }
  const int handle = view::PickPoint(handle_points, camera, x, y, width, height, kHandlePickPixels);
  if (handle >= 0) {
    return {PickHit::Kind::kHandle,
            editor.document().state().handles[static_cast<size_t>(handle)].bone,
            handle_points[static_cast<size_t>(handle)]};
  }
  const std::vector<Vec3> tails = kinematics::TransformedTails(skeleton, posed.transforms);
  const int bone =
      view::PickSegment(tails, posed.tips, camera, x, y, width, height, kBonePickPixels);
  if (bone < 0) return {};
  return {PickHit::Kind::kBone, bone, Vec3::Zero()};
}

bool SelectByClick(edit::Editor& editor, int bone, bool shift) {
  std::vector<int>& selected = editor.selection().bones;
  if (bone < 0) {
    if (!shift) selected.clear();
    return false;
  }
  auto it = std::find(selected.begin(), selected.end(), bone);
  if (shift && it != selected.end() && bone == editor.selection().active_bone()) {
    selected.erase(it);
    return false;
  }
  if (it != selected.end()) selected.erase(it);
  if (!shift) selected.clear();
  selected.push_back(bone);
  return true;
}

}  // namespace marionette::app
