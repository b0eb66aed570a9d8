// Keyframe editing operations on a DocumentState. Each keeps tracks sorted by bone and keys in
// strictly increasing time; callers turn the change into a Command (Command::FromStates) or run
// it inside an Interaction.
#pragma once

#include <span>
#include <vector>

#include "core/animation/track.h"
#include "core/edit/document_state.h"

namespace marionette::edit {

// A key named by its bone and time (seconds). Times within animation::kSameKeyTime are the same
// key.
struct KeyRef {
  int bone = -1;
  double time = 0.0;
  bool operator==(const KeyRef&) const = default;
};

// Keys at `time` for each of `bones`, with the values of `pose` (#bones xzx degrees). An
// existing key at that time is overwritten but keeps its interpolation and handles; a new key gets
// `interpolation`. On a quaternion track (imported) the key holds the rotation R(xzx) as a
// quaternion and a new key is linear (slerp), so the track stays lossless.
void InsertKeys(DocumentState* state, std::span<const int> bones, double time,
                const std::vector<Vec3>& pose,
                animation::Interpolation interpolation = animation::Interpolation::kCatmullRom);

// Translation keys at `time` for each of `bones` with `translations` (#bones, canonical frames,
// rest-space units), into the bone's translation track (created for a bone without one). An
// existing key at that time keeps its interpolation and tangents; a new key takes its previous
// key's interpolation (the next key's when it comes first) where that is step, linear or
// Catmull-Rom, else Catmull-Rom (a cubic-spline key needs tangents the editor does not set).
void InsertTranslationKeys(DocumentState* state, std::span<const int> bones, double time,
                           const std::vector<Vec3>& translations);

// Removes the keys; tracks left without keys are removed. Unknown refs are ignored.
void DeleteKeys(DocumentState* state, std::span<const KeyRef> keys);

// Moves the keys by `dt` seconds; with snap_fps > 0 each moved time is rounded to the nearest
// frame. Times stay ≥ 0. A moved key landing on an unmoved key replaces it. Returns the new refs
// of the moved keys, in the order given.
std::vector<KeyRef> MoveKeys(DocumentState* state, std::span<const KeyRef> keys, double dt,
                             double snap_fps);

// Sets the interpolation of the segments that start at these keys, keeping each curve where the
// target can represent it (animation::ConvertInterpolation). Quaternion tracks take no Bézier.
void SetInterpolation(DocumentState* state, std::span<const KeyRef> keys,
                      animation::Interpolation interpolation);

// The track of `bone`, or nullptr; the key of `track` at `time` (within kSameKeyTime), or nullptr.
animation::Track* FindTrack(animation::Clip* clip, int bone);
animation::Key* FindKey(animation::Track* track, double time);
// Puts `key` into the track of `bone` (created in bone order when missing) in time order,
// replacing a key at the same time.
void PlaceKey(animation::Clip* clip, int bone, const animation::Key& key);

// All keys of the clip, bone by bone in time order.
std::vector<KeyRef> AllKeys(const animation::Clip& clip);

}  // namespace marionette::edit
