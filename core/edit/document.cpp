#include "core/edit/document.h"

#include <algorithm>
#include <atomic>
#include <cassert>

#include "core/animation/sample_track.h"

namespace marionette::edit {

uint64_t Document::NextRevision() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

Document::Document(rig::Rig rig, DocumentState state, std::string path, std::string rig_path,
                   DocumentSource source)
    : rig_(std::move(rig)),
      state_(std::move(state)),
      path_(std::move(path)),
      rig_path_(rig_path.empty() ? path_ : std::move(rig_path)),
      source_(std::move(source)) {
  std::sort(state_.clip.tracks.begin(), state_.clip.tracks.end(),
            [](const animation::Track& a, const animation::Track& b) { return a.bone < b.bone; });
  assert(state_.pose_override.empty() ||
         static_cast<int>(state_.pose_override.size()) == rig_.skeleton.size());
}

std::vector<animation::Clip> Document::AllClips() const {
  std::vector<animation::Clip> all = state_.clips;
  if (all.empty()) return {state_.clip};
  all[static_cast<size_t>(state_.clip_index)] = state_.clip;
  return all;
}

std::vector<Vec3> Document::PoseAt(double t) const {
  if (!state_.pose_override.empty()) return state_.pose_override;
  std::vector<Vec3> xzx;
  animation::SampleClip(state_.clip, t, bone_count(), &xzx);
  return xzx;
}

}  // namespace marionette::edit
