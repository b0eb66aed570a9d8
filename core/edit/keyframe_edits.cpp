#include "core/edit/keyframe_edits.h"

#include <algorithm>
#include <cmath>

#include "core/animation/handle_edits.h"
#include "core/kinematics/euler_angles_to_transform.h"

namespace marionette::edit {
namespace {

using animation::Key;
using animation::Track;

// The track of `bone`, created (in bone order) when missing.
Track* TrackFor(animation::Clip* clip, int bone) {
  auto& tracks = clip->tracks;
  auto it = std::lower_bound(tracks.begin(), tracks.end(), bone,
                             [](const Track& t, int b) { return t.bone < b; });
  if (it == tracks.end() || it->bone != bone) it = tracks.insert(it, Track{bone, {}});
  return &*it;
}

// Puts `key` into `track` in time order, replacing a key at the same time.
void PlaceKeyIn(Track* track, const Key& key) {
  if (Key* existing = FindKey(track, key.time)) {
    *existing = key;
    return;
  }
  const auto where = std::lower_bound(track->keys.begin(), track->keys.end(), key.time,
                                      [](const Key& k, double t) { return k.time < t; });
  track->keys.insert(where, key);
}

// The interpolation of a new key at `time` in `keys` (InsertTranslationKeys).
animation::Interpolation NewVectorKeyInterpolation(const std::vector<animation::VectorKey>& keys,
                                                   double time) {
  using animation::Interpolation;
  if (keys.empty()) return Interpolation::kCatmullRom;
  const auto after =
      std::lower_bound(keys.begin(), keys.end(), time,
                       [](const animation::VectorKey& k, double t) { return k.time < t; });
  const Interpolation near = (after == keys.begin() ? *after : *(after - 1)).interpolation;
  const bool editable = near == Interpolation::kStep || near == Interpolation::kLinear ||
                        near == Interpolation::kCatmullRom;
  return editable ? near : Interpolation::kCatmullRom;
}

// The translation key of `bone` at `time` set to `value` (see InsertTranslationKeys).
void PlaceTranslationKey(animation::Clip* clip, int bone, double time, const Vec3& value) {
  auto& tracks = clip->translations;
  auto it = std::lower_bound(tracks.begin(), tracks.end(), bone,
                             [](const animation::VectorTrack& t, int b) { return t.bone < b; });
  if (it == tracks.end() || it->bone != bone) it = tracks.insert(it, {bone, {}});
  std::vector<animation::VectorKey>& keys = it->keys;
  for (animation::VectorKey& key : keys) {
    if (std::abs(key.time - time) <= animation::kSameKeyTime) {
      key.value = value;
      return;
    }
  }
  animation::VectorKey key{time, value, NewVectorKeyInterpolation(keys, time)};
  keys.insert(std::lower_bound(keys.begin(), keys.end(), time,
                               [](const animation::VectorKey& k, double t) { return k.time < t; }),
              key);
}

void DropEmptyTracks(animation::Clip* clip) {
  std::erase_if(clip->tracks, [](const Track& t) { return t.keys.empty(); });
}

}  // namespace

void InsertTranslationKeys(DocumentState* state, std::span<const int> bones, double time,
                           const std::vector<Vec3>& translations) {
  for (int bone : bones) {
    PlaceTranslationKey(&state->clip, bone, time, translations[static_cast<size_t>(bone)]);
  }
}

Track* FindTrack(animation::Clip* clip, int bone) {
  for (Track& t : clip->tracks) {
    if (t.bone == bone) return &t;
  }
  return nullptr;
}

Key* FindKey(Track* track, double time) {
  for (Key& key : track->keys) {
    if (std::abs(key.time - time) <= animation::kSameKeyTime) return &key;
  }
  return nullptr;
}

void PlaceKey(animation::Clip* clip, int bone, const Key& key) {
  PlaceKeyIn(TrackFor(clip, bone), key);
}

void InsertKeys(DocumentState* state, std::span<const int> bones, double time,
                const std::vector<Vec3>& pose, animation::Interpolation interpolation) {
  for (int bone : bones) {
    Track* track = TrackFor(&state->clip, bone);
    Key key{time, pose[static_cast<size_t>(bone)], interpolation};
    if (track->quaternion) {  // an imported track stays a quaternion track (no angles kept)
      key.rotation = Quat(kinematics::EulerAnglesToRotation(key.xzx)).coeffs();
      key.xzx = Vec3::Zero();
      key.interpolation = animation::Interpolation::kLinear;
    }
    if (const Key* existing = FindKey(track, time)) {
      key.interpolation = existing->interpolation;
      key.handles = existing->handles;
      key.in_tangent = existing->in_tangent;
      key.out_tangent = existing->out_tangent;
    }
    PlaceKeyIn(track, key);
  }
}

void DeleteKeys(DocumentState* state, std::span<const KeyRef> keys) {
  for (const KeyRef& ref : keys) {
    Track* track = FindTrack(&state->clip, ref.bone);
    if (track == nullptr) continue;
    std::erase_if(track->keys, [&](const Key& k) {
      return std::abs(k.time - ref.time) <= animation::kSameKeyTime;
    });
  }
  DropEmptyTracks(&state->clip);
}

std::vector<KeyRef> MoveKeys(DocumentState* state, std::span<const KeyRef> keys, double dt,
                             double snap_fps) {
  // Take the moved keys out first, then place them at their new times.
  std::vector<std::pair<int, Key>> moved;
  for (const KeyRef& ref : keys) {
    Track* track = FindTrack(&state->clip, ref.bone);
    Key* key = track ? FindKey(track, ref.time) : nullptr;
    if (key == nullptr) continue;
    moved.emplace_back(ref.bone, *key);
    track->keys.erase(track->keys.begin() + (key - track->keys.data()));
  }
  std::vector<KeyRef> refs;
  for (auto& [bone, key] : moved) {
    double t = std::max(0.0, key.time + dt);
    if (snap_fps > 0) t = std::max(0.0, std::round(t * snap_fps) / snap_fps);
    key.time = t;
    PlaceKey(&state->clip, bone, key);
    refs.push_back({bone, t});
  }
  DropEmptyTracks(&state->clip);
  return refs;
}

void SetInterpolation(DocumentState* state, std::span<const KeyRef> keys,
                      animation::Interpolation interpolation) {
  for (const KeyRef& ref : keys) {
    Track* track = FindTrack(&state->clip, ref.bone);
    Key* key = track ? FindKey(track, ref.time) : nullptr;
    if (key == nullptr) continue;
    if (!track->quaternion) {
      animation::ConvertInterpolation(track->keys, static_cast<size_t>(key - track->keys.data()),
                                      interpolation);
    } else if (interpolation != animation::Interpolation::kBezier) {
      key->interpolation = interpolation;  // a quaternion key has no angle handles
    }
  }
}

std::vector<KeyRef> AllKeys(const animation::Clip& clip) {
  std::vector<KeyRef> refs;
  for (const Track& t : clip.tracks) {
    for (const Key& k : t.keys) refs.push_back({t.bone, k.time});
  }
  return refs;
}

}  // namespace marionette::edit
