#include "core/view/motion_trail.h"

#include "core/frame/evaluate_frame.h"
#include "core/frame/float_rig.h"

namespace marionette::view {

const std::vector<Vec3>& MotionTrail::Points(const edit::Document& document, int bone) {
  if (revision_ == document.revision() && bone_ == bone) return points_;
  const edit::DocumentState& state = document.state();
  points_.clear();
  // Sampling and forward kinematics by the float kernels (compiled_clip.h,
  // forward_kinematics_f.h): a trail is drawn in float, never measured, and its points are within
  // 1e-6 × the skeleton's extent of the double ones. Frames in order: the cursors make each
  // sample O(1).
  const frame::FloatRig skeleton = frame::MakeFloatRig(document.rig(), /*with_skin=*/false);
  const animation::CompiledClip compiled(state.clip, document.bone_count());
  animation::ClipCursors cursors;
  for (int f = state.range.start_frame; f <= state.range.end_frame; ++f) {
    const frame::Frame posed =
        frame::EvaluateFrame(document.rig(), state.clip, compiled, &cursors, f / state.range.fps,
                             {.float_kernels = true}, &skeleton);
    points_.push_back(posed.tips[static_cast<size_t>(bone)]);
  }
  revision_ = document.revision();
  bone_ = bone;
  return points_;
}

}  // namespace marionette::view
