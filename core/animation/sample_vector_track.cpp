#include "core/animation/sample_vector_track.h"

#include <algorithm>
#include <cassert>

#include "core/animation/catmull_rom.h"

namespace marionette::animation {
namespace {

// The Catmull-Rom tangent (per second) at key k of ≥ 2 keys: DESIGN §2's, one-sided at the ends.
Vec3 VectorTangent(std::span<const VectorKey> keys, size_t k) {
  const size_t before = k == 0 ? 0 : k - 1;
  const size_t after = std::min(k + 1, keys.size() - 1);
  return (keys[after].value - keys[before].value) / (keys[after].time - keys[before].time);
}

// The value in segment k (t_k ≤ t < t_{k+1}).
Vec3 SegmentValue(std::span<const VectorKey> keys, size_t k, double t) {
  const VectorKey &a = keys[k], &b = keys[k + 1];
  const double delta = b.time - a.time;
  const double s = (t - a.time) / delta;
  switch (a.interpolation) {
    case Interpolation::kStep:
      return a.value;
    case Interpolation::kLinear:
      return a.value + s * (b.value - a.value);
    case Interpolation::kCubicSpline:
      return HermiteValue(s, delta, a.value, a.out_tangent, b.value, b.in_tangent);
    case Interpolation::kCatmullRom:
    case Interpolation::kBezier:
      break;
  }
  return HermiteValue(s, delta, a.value, VectorTangent(keys, k), b.value,
                      VectorTangent(keys, k + 1));
}

void SampleTracks(const std::vector<VectorTrack>& tracks, double t, int bone_count,
                  const Vec3& none, std::vector<Vec3>* out) {
  out->clear();
  if (tracks.empty()) return;
  out->assign(static_cast<size_t>(bone_count), none);
  for (const VectorTrack& track : tracks) {
    if (track.bone >= 0 && track.bone < bone_count && !track.keys.empty()) {
      (*out)[static_cast<size_t>(track.bone)] = SampleVectorKeys(track.keys, t);
    }
  }
}

}  // namespace

std::optional<std::vector<VectorKey>> AsCubicSplineKeys(std::span<const VectorKey> keys) {
  if (keys.empty()) return std::nullopt;
  std::vector<VectorKey> out(keys.begin(), keys.end());
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    const VectorKey &a = keys[k], &b = keys[k + 1];
    switch (a.interpolation) {
      case Interpolation::kStep:
        return std::nullopt;
      case Interpolation::kLinear:
        out[k].out_tangent = out[k + 1].in_tangent = (b.value - a.value) / (b.time - a.time);
        break;
      case Interpolation::kCubicSpline:
        out[k].out_tangent = a.out_tangent;
        out[k + 1].in_tangent = b.in_tangent;
        break;
      case Interpolation::kCatmullRom:
      case Interpolation::kBezier:
        out[k].out_tangent = VectorTangent(keys, k);
        out[k + 1].in_tangent = VectorTangent(keys, k + 1);
        break;
    }
  }
  for (VectorKey& key : out) key.interpolation = Interpolation::kCubicSpline;
  if (out.size() == 1) out[0].in_tangent = out[0].out_tangent = Vec3::Zero();
  out.front().in_tangent = Vec3::Zero();  // before the first key and after the last: clamped
  out.back().out_tangent = Vec3::Zero();
  return out;
}

Vec3 SampleVectorKeys(std::span<const VectorKey> keys, double t) {
  assert(!keys.empty() && "a vector track has keys");
  if (!(t > keys.front().time)) return keys.front().value;  // also catches NaN t
  if (t >= keys.back().time) return keys.back().value;
  const auto right = std::upper_bound(keys.begin(), keys.end(), t,
                                      [](double x, const VectorKey& key) { return x < key.time; });
  return SegmentValue(keys, static_cast<size_t>(right - keys.begin()) - 1, t);
}

void SampleClipTranslations(const Clip& clip, double t, int bone_count,
                            std::vector<Vec3>* translations) {
  SampleTracks(clip.translations, t, bone_count, Vec3::Zero(), translations);
}

void SampleClipScales(const Clip& clip, double t, int bone_count, std::vector<Vec3>* scales) {
  SampleTracks(clip.scales, t, bone_count, Vec3::Ones(), scales);
}

}  // namespace marionette::animation
