// CompiledClip: a clip compiled once (after each edit) for fast float sampling, one CompiledTrack
// (compiled_track.h) per bone, with a playback cursor per bone. The kernel beside SampleClip and
// SampleRootTranslation (sample_track.h), which stay the double reference.
//
// Precision: each bone's sample within CompiledTrack's contract of the reference (angles within
// 1e-6 × (1° + the largest |key angle|), quaternions within 1e-6 per component); the root
// translation and the bones' translations and scales are sampled in double, exactly as the
// reference samples them.
#pragma once

#include <cstdint>
#include <vector>

#include "core/animation/compiled_track.h"
#include "core/animation/track.h"

namespace marionette::animation {

// The segment of each bone's previous sample (#bones, 0 at first): playback finds the next
// sample's segment in O(1). Any values are valid; a stale cursor only costs a search.
using ClipCursors = std::vector<uint32_t>;

class CompiledClip {
 public:
  CompiledClip() = default;
  // `clip` over a skeleton of `bone_count` bones (tracks of other bones are ignored, as
  // SampleClip ignores them).
  CompiledClip(const Clip& clip, int bone_count);

  int bone_count() const { return static_cast<int>(tracks_.size()); }
  // Whether bone b's track holds quaternions (an imported, lossless track).
  bool quaternion(int bone) const { return tracks_[static_cast<size_t>(bone)].quaternion(); }

  // Bone b at t seconds: (θ1, θ2, θ3, 0) degrees for an angle track or a bone without one, the
  // unit rotation (x, y, z, w) for a quaternion track. *cursor: that bone's ClipCursors entry.
  Float4 Sample(int bone, double t, uint32_t* cursor) const {
    return tracks_[static_cast<size_t>(bone)].Sample(t, cursor);
  }
  // The same, the angles less their whole turns (in *turns; CompiledTrack::Sample).
  Float4 Sample(int bone, double t, uint32_t* cursor, Float4* turns) const {
    return tracks_[static_cast<size_t>(bone)].Sample(t, cursor, turns);
  }
  // The root translation at t (rest-space units), as SampleRootTranslation gives it.
  Vec3 RootTranslation(double t) const;
  // The bones' translations and scales at t, as SampleClipTranslations and SampleClipScales
  // give them (sampled in double; empty when the clip has none).
  void Translations(double t, std::vector<Vec3>* translations) const;
  void Scales(double t, std::vector<Vec3>* scales) const;

 private:
  std::vector<CompiledTrack> tracks_;  // #bones, empty for a bone without a track
  std::vector<TranslationKey> root_translation_;
  Clip vectors_;  // the clip's translation and scale tracks only
  int bone_count_ = 0;
};

}  // namespace marionette::animation
