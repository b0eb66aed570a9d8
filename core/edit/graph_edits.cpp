#include "core/edit/graph_edits.h"

#include <algorithm>
#include <cmath>

#include "core/animation/handle_edits.h"
#include "core/animation/key_handles.h"
#include "core/animation/lossless_angle_track.h"

namespace marionette::edit {
namespace {

using animation::CurvePoint;
using animation::GraphPart;
using animation::GraphPoint;
using animation::HandleSide;
using animation::Key;
using animation::Track;

// The angle track of `bone` and the index of its key at `time`; nothing otherwise. A quaternion
// track that angles represent exactly becomes that angle track (animation::LosslessAngleTrack).
struct KeyPlace {
  Track* track = nullptr;
  size_t index = 0;
};
std::optional<KeyPlace> FindAngleKey(animation::Clip* clip, int bone, double time) {
  Track* track = FindTrack(clip, bone);
  if (track == nullptr) return std::nullopt;
  if (track->quaternion) {
    std::optional<Track> angles = animation::LosslessAngleTrack(*track);
    if (!angles) return std::nullopt;
    *track = std::move(angles).value();
  }
  Key* key = FindKey(track, time);
  if (key == nullptr) return std::nullopt;
  return KeyPlace{track, static_cast<size_t>(key - track->keys.data())};
}

HandleSide SideOf(GraphPart part) {
  return part == GraphPart::kInHandle ? HandleSide::kIn : HandleSide::kOut;
}

bool SameKey(const GraphPoint& a, const GraphPoint& b) {
  return a.bone == b.bone && std::abs(a.time - b.time) <= animation::kSameKeyTime;
}

// A key being moved: where it was, the key with its new channel values and time.
struct MovedKey {
  int bone = -1;
  double old_time = 0.0;
  Key key;
};

// Takes the keys of the key points out of their tracks, with the targets applied.
std::vector<MovedKey> TakeMovedKeys(DocumentState* state, std::span<const GraphPoint> points,
                                    std::span<const CurvePoint> targets, double snap_fps) {
  std::vector<MovedKey> moved;
  for (size_t i = 0; i < points.size(); ++i) {
    const GraphPoint& point = points[i];
    if (point.part != GraphPart::kKey) continue;
    auto same = std::find_if(moved.begin(), moved.end(), [&](const MovedKey& m) {
      return SameKey({m.bone, m.old_time}, point);
    });
    if (same == moved.end()) {
      const std::optional<KeyPlace> place = FindAngleKey(&state->clip, point.bone, point.time);
      if (!place) continue;
      double t = std::max(0.0, targets[i].time);
      if (snap_fps > 0) t = std::max(0.0, std::round(t * snap_fps) / snap_fps);
      Key key = place->track->keys[place->index];
      place->track->keys.erase(place->track->keys.begin() + static_cast<long>(place->index));
      key.time = t;
      same = moved.insert(moved.end(), {point.bone, point.time, key});
    }
    same->key.xzx[point.channel] = targets[i].value;
  }
  return moved;
}

// The new time of the key `point` belongs to.
double NewKeyTime(const std::vector<MovedKey>& moved, const GraphPoint& point) {
  for (const MovedKey& m : moved) {
    if (SameKey({m.bone, m.old_time}, point)) return m.key.time;
  }
  return point.time;
}

bool KeyIsMoved(const std::vector<MovedKey>& moved, const GraphPoint& point) {
  return std::any_of(moved.begin(), moved.end(), [&](const MovedKey& m) {
    return SameKey({m.bone, m.old_time}, point);
  });
}

// The segment starting at `segment` made Bézier (the same curve) when it is Catmull-Rom or
// linear; false when it has no handles to shape (step).
bool MakeBezier(std::span<Key> keys, size_t segment) {
  if (keys[segment].interpolation == animation::Interpolation::kBezier) return true;
  if (!animation::HasShapingHandles(keys[segment].interpolation)) return false;
  animation::ConvertInterpolation(keys, segment, animation::Interpolation::kBezier);
  return true;
}

// Moves a handle. The segments on both sides of its key become Bézier first when they are
// Catmull-Rom or linear (the same curves), so a handle can be dragged on any key as on a Bézier
// one, and the key's other side turns with it (auto handles become aligned).
void MoveHandlePoint(DocumentState* state, const GraphPoint& point, const CurvePoint& target) {
  const std::optional<KeyPlace> place = FindAngleKey(&state->clip, point.bone, point.time);
  if (!place) return;
  const std::span<Key> keys = place->track->keys;
  const size_t k = place->index;
  const bool in = point.part == GraphPart::kInHandle;
  if (in ? k == 0 : k + 1 >= keys.size()) return;  // no segment on that side
  if (!MakeBezier(keys, in ? k - 1 : k)) return;
  const bool has_other = in ? k + 1 < keys.size() : k > 0;
  if (has_other) MakeBezier(keys, in ? k : k - 1);
  const Key& key = keys[k];
  animation::MoveHandle(keys, k, point.channel, SideOf(point.part),
                        {target.time - key.time, target.value - key.xzx[point.channel]});
}

}  // namespace

std::optional<CurvePoint> GraphPointPosition(const animation::Clip& clip, const GraphPoint& point) {
  const Track* found = clip.FindTrack(point.bone);
  const std::optional<Track> angles =
      found ? animation::LosslessAngleTrack(*found) : std::optional<Track>();
  if (!angles) return std::nullopt;
  const Track* track = &*angles;
  const auto key = std::find_if(track->keys.begin(), track->keys.end(), [&](const Key& k) {
    return std::abs(k.time - point.time) <= animation::kSameKeyTime;
  });
  if (key == track->keys.end()) return std::nullopt;
  if (point.part == GraphPart::kKey) return CurvePoint{key->time, key->xzx[point.channel]};
  Track bezier = *track;  // handles as the graph editor shows them
  animation::MakeSegmentsBezier(bezier.keys);
  const animation::HandlePoints handles = animation::KeyHandlePoints(
      bezier.keys, static_cast<size_t>(key - track->keys.begin()), point.channel);
  return point.part == GraphPart::kInHandle ? handles.in : handles.out;
}

std::vector<GraphPoint> PlaceGraphPoints(DocumentState* state, std::span<const GraphPoint> points,
                                         std::span<const CurvePoint> targets, double snap_fps) {
  const std::vector<MovedKey> moved = TakeMovedKeys(state, points, targets, snap_fps);
  for (const MovedKey& m : moved) PlaceKey(&state->clip, m.bone, m.key);
  std::vector<GraphPoint> refs;
  for (size_t i = 0; i < points.size(); ++i) {
    GraphPoint ref = points[i];
    ref.time = NewKeyTime(moved, points[i]);
    if (ref.part != GraphPart::kKey && !KeyIsMoved(moved, points[i])) {
      MoveHandlePoint(state, ref, targets[i]);
    }
    refs.push_back(ref);
  }
  return refs;
}

void SetGraphHandleType(DocumentState* state, std::span<const GraphPoint> points,
                        animation::HandleType type) {
  for (const GraphPoint& point : points) {
    const std::optional<KeyPlace> place = FindAngleKey(&state->clip, point.bone, point.time);
    if (!place) continue;
    const std::span<Key> keys = place->track->keys;
    if (point.part != GraphPart::kKey) {
      animation::SetHandleType(keys, place->index, point.channel, SideOf(point.part), type);
      continue;
    }
    animation::SetHandleType(keys, place->index, point.channel, HandleSide::kOut, type);
    animation::SetHandleType(keys, place->index, point.channel, HandleSide::kIn, type);
  }
}

namespace {

// One eased end: a free flat side 42 % of the segment long, or a vector side.
void SetEaseSide(std::span<Key> keys, size_t k, HandleSide side, bool eased, double span) {
  constexpr double kEaseLength = 0.42;  // of the segment, as CSS's ease curves
  for (int c = 0; c < 3; ++c) {
    if (!eased) {
      animation::SetHandleType(keys, k, c, side, animation::HandleType::kVector);
      continue;
    }
    animation::SetHandleType(keys, k, c, side, animation::HandleType::kFree);
    animation::ChannelHandles& handles = keys[k].handles[c];
    const double dt = kEaseLength * span;
    (side == HandleSide::kIn ? handles.in : handles.out) = {side == HandleSide::kIn ? -dt : dt,
                                                            0.0};
  }
}

}  // namespace

void ApplyEasePreset(DocumentState* state, std::span<const KeyRef> keys, EasePreset preset) {
  const bool ease_start = preset == EasePreset::kEaseIn || preset == EasePreset::kEaseInOut;
  const bool ease_end = preset == EasePreset::kEaseOut || preset == EasePreset::kEaseInOut;
  for (const KeyRef& ref : keys) {
    const std::optional<KeyPlace> place = FindAngleKey(&state->clip, ref.bone, ref.time);
    if (!place || place->index + 1 >= place->track->keys.size()) continue;
    const std::span<Key> track_keys = place->track->keys;
    const size_t k = place->index;
    const double span = track_keys[k + 1].time - track_keys[k].time;
    track_keys[k].interpolation = animation::Interpolation::kBezier;
    SetEaseSide(track_keys, k, HandleSide::kOut, ease_start, span);
    SetEaseSide(track_keys, k + 1, HandleSide::kIn, ease_end, span);
  }
}

}  // namespace marionette::edit
