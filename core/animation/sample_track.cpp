#include "core/animation/sample_track.h"

#include <algorithm>

#include "core/animation/catmull_rom.h"
#include "core/animation/key_handles.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::animation {
namespace {

// The Bézier segments of the three channels at t: the time cubic is solved once when the
// channels' handle times agree (always for computed handle types).
Vec3 BezierValue(const std::vector<Key>& keys, size_t k, double t) {
  Vec3 value;
  double s = 0.0;
  BezierSegment previous{};
  for (int c = 0; c < 3; ++c) {
    const BezierSegment segment = ChannelSegment(keys, k, c);
    if (c == 0 || segment.h0.time != previous.h0.time || segment.h1.time != previous.h1.time) {
      s = ParameterAtTime(segment, t);
    }
    value[c] = BezierValueAt(segment, s);
    previous = segment;
  }
  return value;
}

// Value inside segment k (t_k ≤ t ≤ t_{k+1}) by the left key's interpolation.
Vec3 SegmentValue(const std::vector<Key>& keys, size_t k, double t) {
  const Key& left = keys[k];
  switch (left.interpolation) {
    case Interpolation::kStep:
      return left.xzx;
    case Interpolation::kLinear: {
      const double s = (t - left.time) / (keys[k + 1].time - left.time);
      return left.xzx + s * (keys[k + 1].xzx - left.xzx);
    }
    case Interpolation::kBezier:
      return BezierValue(keys, k, t);
    case Interpolation::kCatmullRom:
    case Interpolation::kCubicSpline:
      break;
  }
  return CatmullRomSegment(keys, k, t);
}

Quat ToQuat(const Vec4& xyzw) { return Quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]); }

// Rotation inside segment k of a quaternion track (glTF Appendix C for the cubic spline).
Quat QuaternionSegment(const std::vector<Key>& keys, size_t k, double t) {
  const Key &a = keys[k], &b = keys[k + 1];
  const double dt = b.time - a.time, s = (t - a.time) / dt;
  switch (a.interpolation) {
    case Interpolation::kStep:
      return ToQuat(a.rotation).normalized();
    case Interpolation::kCubicSpline: {
      const double s2 = s * s, s3 = s2 * s;
      const Vec4 v = (2 * s3 - 3 * s2 + 1) * a.rotation + (s3 - 2 * s2 + s) * dt * a.out_tangent +
                     (-2 * s3 + 3 * s2) * b.rotation + (s3 - s2) * dt * b.in_tangent;
      return ToQuat(v).normalized();
    }
    case Interpolation::kLinear:
    case Interpolation::kCatmullRom:
    case Interpolation::kBezier:
      break;
  }
  const Quat qa = ToQuat(a.rotation).normalized();
  Quat qb = ToQuat(b.rotation).normalized();
  if (qa.dot(qb) < 0) qb.coeffs() = -qb.coeffs();  // the shortest path
  return qa.slerp(s, qb).normalized();
}

// The last key with time <= t, for keys[0].time <= t: std::upper_bound − 1, as a branch-free
// binary search (its loop count depends only on #keys), because scrubbing to random times
// mispredicts upper_bound's data-dependent branches about every other step.
size_t LastKeyAtOrBefore(const std::vector<Key>& keys, double t) {
  size_t base = 0;
  for (size_t n = keys.size(); n > 1; n -= n / 2) {
    const size_t middle = base + n / 2;
    base = keys[middle].time <= t ? middle : base;
  }
  return base;
}

// True when t lies in segment k of keys (closed on the left, open on the right).
bool InSegment(const std::vector<Key>& keys, size_t k, double t) {
  return k + 1 < keys.size() && keys[k].time <= t && t < keys[k + 1].time;
}

}  // namespace

Vec3 SampleTrack(const Track& track, double t) {
  size_t hint = 0;
  return SampleTrack(track, t, &hint);
}

Quat SampleTrackRotation(const Track& track, double t) {
  const std::vector<Key>& keys = track.keys;
  if (keys.empty()) return Quat::Identity();
  if (!(t > keys.front().time)) return ToQuat(keys.front().rotation).normalized();
  if (t >= keys.back().time) return ToQuat(keys.back().rotation).normalized();
  return QuaternionSegment(keys, LastKeyAtOrBefore(keys, t), t);
}

Vec3 SampleTrack(const Track& track, double t, size_t* segment_hint) {
  const std::vector<Key>& keys = track.keys;
  if (keys.empty()) return Vec3::Zero();
  if (track.quaternion) {
    return kinematics::RotationToEulerAngles(SampleTrackRotation(track, t).toRotationMatrix());
  }
  if (!(t > keys.front().time)) return keys.front().xzx;  // also catches NaN t
  if (t >= keys.back().time) return keys.back().xzx;
  size_t k = *segment_hint;
  if (!InSegment(keys, k, t)) {
    if (InSegment(keys, k + 1, t)) {
      ++k;
    } else {
      k = LastKeyAtOrBefore(keys, t);
    }
  }
  *segment_hint = k;
  return SegmentValue(keys, k, t);
}

void SampleClip(const Clip& clip, double t, int bone_count, std::vector<Vec3>* xzx) {
  xzx->assign(static_cast<size_t>(bone_count), Vec3::Zero());
  for (const Track& track : clip.tracks) {
    if (track.bone >= 0 && track.bone < bone_count) {
      (*xzx)[static_cast<size_t>(track.bone)] = SampleTrack(track, t);
    }
  }
}

Vec3 SampleRootTranslation(const Clip& clip, double t) {
  const std::vector<TranslationKey>& keys = clip.root_translation;
  if (keys.empty()) return Vec3::Zero();
  if (!(t > keys.front().time)) return keys.front().offset;  // also catches NaN t
  if (t >= keys.back().time) return keys.back().offset;
  const auto right =
      std::upper_bound(keys.begin(), keys.end(), t,
                       [](double x, const TranslationKey& key) { return x < key.time; });
  const TranslationKey& a = *(right - 1);
  const double s = (t - a.time) / (right->time - a.time);
  return a.offset + s * (right->offset - a.offset);
}

}  // namespace marionette::animation
