#include "core/animation/sample_track.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/animation/catmull_rom.h"
#include "core/animation/key_handles.h"
#include "core/kinematics/rotation_to_euler_angles.h"

namespace marionette::animation {
namespace {

// A key's time and its three values, θ1, θ2, θ3, in four lanes: the slopes of the three channels
// between two keys are then one vector division (the first lane, time over time, is not used).
struct Lanes {
  double lane[4];
};

Lanes TimeAndValues(const Key& key) { return {{key.time, key.xzx[0], key.xzx[1], key.xzx[2]}}; }

// (a − b) / (a − b)[0], lane by lane: the slopes of the channels from key b to key a.
Lanes Slopes(const Lanes& a, const Lanes& b) {
  const double dt = a.lane[0] - b.lane[0];
  Lanes out;
  for (int i = 0; i < 4; ++i) out.lane[i] = (a.lane[i] - b.lane[i]) / dt;
  return out;
}

// The auto-clamped slopes (AutoClampedSlope) at a key from the slopes of the segments before and
// after it and the slope through its neighbours, lane by lane, with the same operations:
// copysign(min(|through|, limit), through) is `through` itself or ±limit, and the branches are
// selects because extrema come at random.
Lanes ClampedSlopes(const Lanes& before, const Lanes& after, const Lanes& through) {
  Lanes out;
  for (int i = 0; i < 4; ++i) {
    const double limit = 3 * std::min(std::abs(before.lane[i]), std::abs(after.lane[i]));
    const double signed_limit = through.lane[i] < 0 ? -limit : limit;
    const double clamped = limit < std::abs(through.lane[i]) ? signed_limit : through.lane[i];
    out.lane[i] = before.lane[i] * after.lane[i] <= 0 ? 0.0 : clamped;
  }
  return out;
}

// True when MonotoneInTime leaves the handle times h0 (of key t0's out-handle) and h1 (of key
// t1's in-handle) unchanged: ClampHandle's test on both handles, and neither points backwards.
bool HandleTimesWithinSpan(double t0, double h0, double h1, double t1) {
  const double out_dt = h0 - t0, in_dt = h1 - t1;
  const bool h0_kept = std::abs(out_dt) <= (out_dt > 0 ? t1 - t0 : t0 - t0) || out_dt == 0;
  const bool h1_kept = std::abs(in_dt) <= (in_dt > 0 ? t1 - t1 : t1 - t0) || in_dt == 0;
  return h0_kept && h1_kept && !(h0 < t0) && !(h1 > t1);
}

// True when the out-handles of `left` and the in-handles of `right` are auto-clamped on all three
// channels (one branch for the six tests).
bool AllAutoClamped(const Key& left, const Key& right) {
  bool all = true;
  for (int c = 0; c < 3; ++c) {
    all &= left.handles[c].out_type == HandleType::kAutoClamped;
    all &= right.handles[c].in_type == HandleType::kAutoClamped;
  }
  return all;
}

// f · x lane by lane.
Lanes Scaled(double f, const Lanes& x) {
  Lanes out;
  for (int i = 0; i < 4; ++i) out.lane[i] = f * x.lane[i];
  return out;
}

// BezierValueAt at parameter s on the three channels of the segment from key a to key b whose
// handles are the keys' values plus the offsets d0 (out of a) and d1 (into b), lane by lane (the
// first lane is not used). Not inlined, so that the offsets, products dt · slope, are rounded
// before they are added rather than fused into multiply-adds, as in ChannelSegment.
[[gnu::noinline]] Vec3 CubicValue(const Key& a, const Lanes& d0, const Key& b, const Lanes& d1,
                                  double s) {
  const Lanes p0 = TimeAndValues(a), p1 = TimeAndValues(b);
  Lanes value;
  for (int i = 0; i < 4; ++i) {
    const double x0 = p0.lane[i], x1 = x0 + d0.lane[i], x3 = p1.lane[i], x2 = x3 + d1.lane[i];
    const double ca = x3 - 3 * x2 + 3 * x1 - x0, cb = 3 * x2 - 6 * x1 + 3 * x0,
                 cc = 3 * x1 - 3 * x0;
    value.lane[i] = ((ca * s + cb) * s + cc) * s + x0;
  }
  return Vec3(value.lane[1], value.lane[2], value.lane[3]);
}

// ParameterAtTime(segment, t) for a segment with key times t0 < t1 and handle times h0, h1 that
// MonotoneInTime leaves unchanged, so that h0 − t0 and h1 − t0 lie within [0, t1 − t0] up to
// rounding. It takes ParameterAtTime's linear path, (t − t0) / (t1 − t0), when the time cubic's
// s³ and s² coefficients are within ParameterAtTime's tolerance less 1e-14 / 2 · (t1 − t0)
// (22 ε (t1 − t0)): computed in another order they differ from ParameterAtTime's by at most
// 11 ε (t1 − t0), so ParameterAtTime takes its linear path too. Otherwise it calls ParameterAtTime.
double LinearParameterAtTime(double t0, double h0, double h1, double t1, double t) {
  if (t <= t0) return 0;
  if (t >= t1) return 1;
  const double span = t1 - t0, x1 = h0 - t0, x2 = h1 - t0;
  const double a = span - 3 * x2 + 3 * x1, b = 3 * x2 - 6 * x1;
  const double tolerance =
      8 * std::numeric_limits<double>::epsilon() * (std::abs(t0) + std::abs(t1)) + 0.5e-14 * span;
  if (std::abs(a) <= tolerance && std::abs(b) <= tolerance) {
    return std::clamp((t - t0) / span, 0.0, 1.0);
  }
  return ParameterAtTime({{t0, 0}, {h0, 0}, {h1, 0}, {t1, 0}}, t);
}

// The Bézier segments of the three channels at t, each from ChannelSegment: the time cubic is
// solved once when the channels' handle times agree (always for computed handle types).
[[gnu::noinline]] Vec3 ChannelSegmentsValue(const std::vector<Key>& keys, size_t k, double t) {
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

// Segment k's value at t by its Bézier segments, as ChannelSegmentsValue. When the out-handles of
// key k and the in-handles of key k + 1 are auto-clamped on all three channels (the default), the
// three channels are computed together, with the operations of ChannelSegment, ParameterAtTime
// and BezierValueAt, so the same result: the segment slopes that neighbouring keys share are
// divided once, and each division is one vector operation for the three channels. Neither
// function is inlined into SampleTrack, whose other interpolations need none of their registers.
[[gnu::noinline]] Vec3 BezierValue(const std::vector<Key>& keys, size_t k, double t) {
  const Key &a = keys[k], &b = keys[k + 1];
  if (!AllAutoClamped(a, b)) return ChannelSegmentsValue(keys, k, t);
  const Lanes p0 = TimeAndValues(a), p1 = TimeAndValues(b);
  const Lanes segment = Slopes(p1, p0);
  const double third = (b.time - a.time) / 3;  // both handles' time extent
  Lanes out_slope{}, in_slope{};               // flat at the end keys
  if (k > 0) {
    const Lanes before = TimeAndValues(keys[k - 1]);
    out_slope = ClampedSlopes(Slopes(p0, before), segment, Slopes(p1, before));
  }
  if (k + 2 < keys.size()) {
    const Lanes after = TimeAndValues(keys[k + 2]);
    in_slope = ClampedSlopes(segment, Slopes(after, p1), Slopes(after, p0));
  }
  const double in_dt = -1.0 * third;
  const double h0 = a.time + third, h1 = b.time + in_dt;
  if (!HandleTimesWithinSpan(a.time, h0, h1, b.time)) return ChannelSegmentsValue(keys, k, t);
  const double s = LinearParameterAtTime(a.time, h0, h1, b.time, t);
  return CubicValue(a, Scaled(third, out_slope), b, Scaled(in_dt, in_slope), s);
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
  return SampleRootTranslation(clip.root_translation, t);
}

Vec3 SampleRootTranslation(std::span<const TranslationKey> keys, double t) {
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
