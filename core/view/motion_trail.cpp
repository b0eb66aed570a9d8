#include "core/view/motion_trail.h"

#include "core/frame/evaluate_frame.h"
#include "core/frame/float_rig.h"

namespace marionette::view {

const std::vector<Vec3>& MotionTrail::Points(const edit::Document& document, int bone) {
  if (revision_ == document.revision() && bone_ == bone) return points_;
  const edit::DocumentState& state = document.state();
  points_.clear();
  // Forward kinematics by the float kernels (forward_kinematics_f.h): a trail is drawn in float,
  // never measured, and within 1e-6 × (1 + the largest translation) of the double FK.
  const frame::FloatRig skeleton = frame::MakeFloatRig(document.rig(), /*with_skin=*/false);
  for (int f = state.range.start_frame; f <= state.range.end_frame; ++f) {
    const frame::Frame posed = frame::EvaluateFrame(document.rig(), state.clip, f / state.range.fps,
                                                    {.float_kernels = true}, &skeleton);
    points_.push_back(posed.tips[static_cast<size_t>(bone)]);
  }
  revision_ = document.revision();
  bone_ = bone;
  return points_;
}

}  // namespace marionette::view
