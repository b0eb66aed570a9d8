#include "core/animation/compiled_clip.h"

#include "core/animation/sample_track.h"

namespace marionette::animation {

CompiledClip::CompiledClip(const Clip& clip, int bone_count)
    : tracks_(static_cast<size_t>(bone_count)), root_translation_(clip.root_translation) {
  for (const Track& track : clip.tracks) {  // a later track of the same bone wins, as in SampleClip
    if (track.bone >= 0 && track.bone < bone_count) {
      tracks_[static_cast<size_t>(track.bone)] = CompiledTrack(track);
    }
  }
}

Vec3 CompiledClip::RootTranslation(double t) const {
  return SampleRootTranslation(root_translation_, t);
}

}  // namespace marionette::animation
