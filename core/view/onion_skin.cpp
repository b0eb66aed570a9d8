#include "core/view/onion_skin.h"

#include "core/frame/evaluate_frame.h"
#include "core/frame/float_rig.h"

namespace marionette::view {

std::vector<double> NeighbourKeyTimes(const animation::Clip& clip, double t) {
  std::vector<double> times;
  if (const std::optional<double> before = animation::PreviousKeyTime(clip, t)) {
    times.push_back(*before);
  }
  if (const std::optional<double> after = animation::NextKeyTime(clip, t)) times.push_back(*after);
  return times;
}

const std::vector<GhostPose>& OnionSkin::Ghosts(const edit::Document& document, double playhead) {
  std::vector<double> times = NeighbourKeyTimes(document.state().clip, playhead);
  if (revision_ == document.revision() && times_ == times) return ghosts_;
  ghosts_.clear();
  // Sampling and forward kinematics by the float kernels (compiled_clip.h,
  // forward_kinematics_f.h): the ghosts' transforms go to the GPU in float anyway.
  const animation::Clip& clip = document.state().clip;
  if (compiled_revision_ != document.revision()) {
    skeleton_ = frame::MakeFloatRig(document.rig(), /*with_skin=*/false);
    compiled_ = animation::CompiledClip(clip, document.bone_count());
    compiled_revision_ = document.revision();
  }
  for (const double t : times) {
    ghosts_.push_back({t, frame::EvaluateFrame(document.rig(), clip, compiled_, nullptr, t,
                                               {.float_kernels = true}, &skeleton_)
                              .transforms});
  }
  revision_ = document.revision();
  times_ = std::move(times);
  return ghosts_;
}

}  // namespace marionette::view
