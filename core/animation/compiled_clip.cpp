#include "core/animation/compiled_clip.h"

#include "core/animation/sample_track.h"
#include "core/animation/sample_vector_track.h"

namespace marionette::animation {

CompiledClip::CompiledClip(const Clip& clip, int bone_count)
    : tracks_(static_cast<size_t>(bone_count)),
      root_translation_(clip.root_translation),
      bone_count_(bone_count) {
  vectors_.translations = clip.translations;
  vectors_.scales = clip.scales;
  for (const Track& track : clip.tracks) {  // a later track of the same bone wins, as in SampleClip
    if (track.bone >= 0 && track.bone < bone_count) {
      tracks_[static_cast<size_t>(track.bone)] = CompiledTrack(track);
    }
  }
}

Vec3 CompiledClip::RootTranslation(double t) const {
  return SampleRootTranslation(root_translation_, t);
}

void CompiledClip::Translations(double t, std::vector<Vec3>* translations) const {
  SampleClipTranslations(vectors_, t, bone_count_, translations);
}

void CompiledClip::Scales(double t, std::vector<Vec3>* scales) const {
  SampleClipScales(vectors_, t, bone_count_, scales);
}

}  // namespace marionette::animation
