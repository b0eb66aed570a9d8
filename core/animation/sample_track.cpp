#include "core/animation/sample_track.h"

#include <algorithm>
#include <cmath>

#include "core/animation/catmull_rom.h"
#include "core/animation/key_handles.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::animation {
namespace {

// The auto-clamped slope (AutoClampedSlope) of channel c at a key from the slopes of the segments
// before and after it and the slope through its neighbours, as AutoClampedSlope computes them.
double ClampedSlope(double before, double after, double through) {
  const double limit = 3 * std::min(std::abs(before), std::abs(after));
  const double signed_limit = through < 0 ? -limit : limit;
  const double clamped = limit < std::abs(through) ? signed_limit : through;
  return before * after <= 0 ? 0.0 : clamped;
}

// Segment k's handle offsets when the out-handles of key k and the in-handles of key k + 1 are
// auto-clamped on all three channels: EffectiveHandle's results, computed for the three channels
// together so the segment slopes that neighbouring keys share are divided once. The out-handles
// are (dt, out_dv), the in-handles (−dt, in_dv).
struct AutoClampedOffsets {
  double dt;
  Vec3 out_dv;
  Vec3 in_dv;
};

// Not inlined, so that adding the offsets to the keys' values rounds the products dt · slope
// first, as ChannelSegment does (a fused multiply-add would round once).
[[gnu::noinline]] AutoClampedOffsets SegmentAutoClampedOffsets(const std::vector<Key>& keys,
                                                               size_t k) {
  const size_t n = keys.size();
  const Key &a = keys[k], &b = keys[k + 1];
  const double third = (b.time - a.time) / 3;
  const Vec3 slope = (b.xzx - a.xzx) / (b.time - a.time);  // segment k
  Vec3 out_slope = Vec3::Zero(), in_slope = Vec3::Zero();  // the end keys' slopes are flat
  if (k > 0) {
    const Key& before = keys[k - 1];
    const Vec3 before_slope = (a.xzx - before.xzx) / (a.time - before.time);
    const Vec3 through = (b.xzx - before.xzx) / (b.time - before.time);
    for (int c = 0; c < 3; ++c) out_slope[c] = ClampedSlope(before_slope[c], slope[c], through[c]);
  }
  if (k + 2 < n) {
    const Key& after = keys[k + 2];
    const Vec3 after_slope = (after.xzx - b.xzx) / (after.time - b.time);
    const Vec3 through = (after.xzx - a.xzx) / (after.time - a.time);
    for (int c = 0; c < 3; ++c) in_slope[c] = ClampedSlope(slope[c], after_slope[c], through[c]);
  }
  const double in_dt = -1.0 * third;
  return {third, third * out_slope, in_dt * in_slope};
}

// True when MonotoneInTime leaves the handle times t0 + out_dt and t1 + in_dt (and so the whole
// segment) unchanged: ClampHandle's test on both handles and neither pointing backwards.
bool HandleTimesWithinSpan(double t0, double h0, double h1, double t1) {
  const double out_dt = h0 - t0, in_dt = h1 - t1;
  const bool h0_kept = std::abs(out_dt) <= (out_dt > 0 ? t1 - t0 : t0 - t0) || out_dt == 0;
  const bool h1_kept = std::abs(in_dt) <= (in_dt > 0 ? t1 - t1 : t1 - t0) || in_dt == 0;
  return h0_kept && h1_kept && !(h0 < t0) && !(h1 > t1);
}

bool AllAutoClamped(const Key& left, const Key& right) {
  for (int c = 0; c < 3; ++c) {
    if (left.handles[c].out_type != HandleType::kAutoClamped ||
        right.handles[c].in_type != HandleType::kAutoClamped) {
      return false;
    }
  }
  return true;
}

// The Bézier segments of the three channels at t: the time cubic is solved once when the
// channels' handle times agree (always for computed handle types). When all of the segment's
// handle sides are auto-clamped (the default), the handles are computed for the three channels
// at once (the same values as ChannelSegment's).
Vec3 BezierValue(const std::vector<Key>& keys, size_t k, double t) {
  Vec3 value;
  if (AllAutoClamped(keys[k], keys[k + 1])) {
    const AutoClampedOffsets offsets = SegmentAutoClampedOffsets(keys, k);
    const Key &a = keys[k], &b = keys[k + 1];
    const double h0 = a.time + offsets.dt, h1 = b.time + -1.0 * offsets.dt;
    if (HandleTimesWithinSpan(a.time, h0, h1, b.time)) {
      const Vec3 v0 = a.xzx + offsets.out_dv, v1 = b.xzx + offsets.in_dv;
      const BezierSegment segment{{a.time, 0}, {h0, 0}, {h1, 0}, {b.time, 0}};
      const double s = ParameterAtTime(segment, t);
      const Vec3 &x0 = a.xzx, &x3 = b.xzx;
      const Vec3 ca = x3 - 3 * v1 + 3 * v0 - x0;
      const Vec3 cb = 3 * v1 - 6 * v0 + 3 * x0;
      const Vec3 cc = 3 * v0 - 3 * x0;
      return ((ca * s + cb) * s + cc) * s + x0;
    }
  }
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
