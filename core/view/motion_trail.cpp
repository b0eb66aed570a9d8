#include "core/view/motion_trail.h"

#include "core/frame/evaluate_frame.h"

namespace marionette::view {

const std::vector<Vec3>& MotionTrail::Points(const edit::Document& document, int bone) {
  if (revision_ == document.revision() && bone_ == bone) return points_;
  const edit::DocumentState& state = document.state();
  points_.clear();
  for (int f = state.range.start_frame; f <= state.range.end_frame; ++f) {
    const frame::Frame posed =
        frame::EvaluateFrame(document.rig(), state.clip, f / state.range.fps);
    points_.push_back(posed.tips[static_cast<size_t>(bone)]);
  }
  revision_ = document.revision();
  bone_ = bone;
  return points_;
}

}  // namespace marionette::view
