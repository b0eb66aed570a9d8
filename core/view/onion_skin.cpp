#include "core/view/onion_skin.h"

#include "core/frame/evaluate_frame.h"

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
  for (const double t : times) {
    ghosts_.push_back(
        {t, frame::EvaluateFrame(document.rig(), document.state().clip, t).transforms});
  }
  revision_ = document.revision();
  times_ = std::move(times);
  return ghosts_;
}

}  // namespace marionette::view
