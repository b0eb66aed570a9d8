// Onion skin: the poses at the keys just before and just after the playhead, drawn as ghosts;
// cached per document revision and those key times (each costs forward kinematics).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/animation/compiled_clip.h"
#include "core/animation/track.h"
#include "core/base/math_types.h"
#include "core/edit/document.h"
#include "core/frame/float_rig.h"

namespace marionette::view {

// The time of the key before `t` and of the key after it (any track), those that exist.
std::vector<double> NeighbourKeyTimes(const animation::Clip& clip, double t);

struct GhostPose {
  double time = 0.0;      // seconds: a key time
  AffineList transforms;  // #bones, rest -> posed space, the clip at `time`
};

class OnionSkin {
 public:
  // The ghosts at NeighbourKeyTimes(document's clip, playhead), earlier first.
  const std::vector<GhostPose>& Ghosts(const edit::Document& document, double playhead);

 private:
  std::optional<uint64_t> revision_;  // nothing: not computed yet
  // The float skeleton and the clip compiled at compiled_revision_ (the ghosts' times change
  // during playback, the document only with an edit).
  frame::FloatRig skeleton_;
  animation::CompiledClip compiled_;
  std::optional<uint64_t> compiled_revision_;
  std::vector<double> times_;
  std::vector<GhostPose> ghosts_;
};

}  // namespace marionette::view
