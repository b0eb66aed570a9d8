#include "core/animation/compiled_track.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/animation/key_handles.h"
#include "core/animation/sample_track.h"

namespace marionette::animation {
namespace {

Float4 ToFloat4(double x, double y, double z, double w) {
  return Float4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                static_cast<float>(w)};
}

Float4 QuaternionOf(const Quat& q) { return ToFloat4(q.x(), q.y(), q.z(), q.w()); }

// A key's rotation (x, y, z, w) as a unit quaternion.
Quat UnitRotation(const Key& key) {
  return Quat(key.rotation[3], key.rotation[0], key.rotation[1], key.rotation[2]).normalized();
}

// Whether every channel's Bézier handles of segment k sit at the thirds of its time span, so its
// values are a cubic in u.
bool BezierAtThirds(const std::vector<Key>& keys, size_t k) {
  const double span = keys[k + 1].time - keys[k].time;
  for (int c = 0; c < 3; ++c) {
    const BezierSegment b = ChannelSegment(keys, k, c);
    const double tolerance = 1e-12 * std::max(1.0, std::abs(keys[k + 1].time));
    if (std::abs(b.h0.time - (b.p0.time + span / 3)) > tolerance ||
        std::abs(b.h1.time - (b.p1.time - span / 3)) > tolerance) {
      return false;
    }
  }
  return true;
}

// The cubic through v(0), v(⅓), v(⅔), v(1), by power: rows A, B, C, D.
void FitCubic(const Vec4 v[4], Float4 rows[4]) {
  const Vec4 a = v[0];
  const Vec4 b = (-11 * v[0] + 18 * v[1] - 9 * v[2] + 2 * v[3]) / 2;
  const Vec4 c = (18 * v[0] - 45 * v[1] + 36 * v[2] - 9 * v[3]) / 2;
  const Vec4 d = (-9 * v[0] + 27 * v[1] - 27 * v[2] + 9 * v[3]) / 2;
  const Vec4* by_power[4] = {&a, &b, &c, &d};
  for (int p = 0; p < 4; ++p) {
    rows[p] = ToFloat4((*by_power[p])[0], (*by_power[p])[1], (*by_power[p])[2], (*by_power[p])[3]);
  }
}

// sin x for x in [0, π/2]: the Taylor series to x¹¹ (relative error below 6e-8 there).
float SinOnQuarter(float x) {
  const float x2 = x * x;
  return x * (1 + x2 * (-1.0f / 6 +
                        x2 * (1.0f / 120 + x2 * (-1.0f / 5040 +
                                                 x2 * (1.0f / 362880 + x2 * (-1.0f / 39916800))))));
}

// The whole turns of the angles of v (lanes 0–2): 360° × the nearest integer to each / 360°;
// lane 3 zero. An angle less its turns lies within ±180°, where float resolves it to 1e-5°.
Vec4 Turns(const Vec4& v) {
  Vec4 turns = Vec4::Zero();
  for (int c = 0; c < 3; ++c) turns[c] = 360.0 * std::nearbyint(v[c] / 360.0);
  return turns;
}

Float4 ToFloat4(const Vec4& v) { return ToFloat4(v[0], v[1], v[2], v[3]); }

Float4 Normalised(const Float4& q) {
  const float n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return n2 > 0 ? q * (1.0f / std::sqrt(n2)) : Float4{0, 0, 0, 1};
}

}  // namespace

CompiledTrack::CompiledTrack(const Track& track) : quaternion_(track.quaternion) {
  const std::vector<Key>& keys = track.keys;
  if (keys.empty()) return;
  for (const Key& key : keys) times_.push_back(key.time);
  const auto value = [&](double t) -> Vec4 {
    if (quaternion_) {
      const Quat q = SampleTrackRotation(track, t);
      return Vec4(q.x(), q.y(), q.z(), q.w());
    }
    const Vec3 x = SampleTrack(track, t);
    return Vec4(x.x(), x.y(), x.z(), 0);
  };
  // An angle value and its turns, in float: (v − turns, turns).
  const auto reduced = [&](const Vec4& v, Float4* turns) {
    const Vec4 n = quaternion_ ? Vec4::Zero() : Turns(v);
    *turns = ToFloat4(n);
    return ToFloat4(Vec4(v - n));
  };
  first_ = reduced(value(keys.front().time), &first_turns_);
  last_ = reduced(value(keys.back().time), &last_turns_);
  for (size_t k = 0; k + 1 < keys.size(); ++k) {
    Segment s;
    const double t0 = keys[k].time, t1 = keys[k + 1].time;
    s.inverse_duration = 1.0 / (t1 - t0);
    const Interpolation how = keys[k].interpolation;
    if (how == Interpolation::kStep) {
      s.rows[0] = reduced(value(t0), &s.turns);
    } else if (quaternion_ && how != Interpolation::kCubicSpline) {
      s.kind = Kind::kSlerp;
      const Quat a = UnitRotation(keys[k]);
      Quat b = UnitRotation(keys[k + 1]);
      if (a.dot(b) < 0) b.coeffs() = -b.coeffs();  // the shortest path
      s.rows[0] = QuaternionOf(a);
      s.rows[1] = QuaternionOf(b);
      const double dot = std::min(1.0, a.dot(b));
      const double theta = std::acos(dot);
      s.rows[2] = ToFloat4(theta, theta > 0 ? 1.0 / std::sin(theta) : 0.0, 0, 0);
    } else if (!quaternion_ && how == Interpolation::kBezier && !BezierAtThirds(keys, k)) {
      s.kind = Kind::kReference;
      reference_ = track;
    } else {
      // A cubic in u (angle curves; quaternion cubic splines before normalising): the values at
      // the thirds. The quaternion ones come from the keys' Hermite form, unnormalised.
      s.kind = quaternion_ ? Kind::kQuaternionCubic : Kind::kCubic;
      Vec4 v[4];
      for (int i = 0; i < 4; ++i) {
        const double u = i / 3.0, t = i == 3 ? t1 : t0 + u * (t1 - t0);
        if (quaternion_) {
          const Key &a = keys[k], &b = keys[k + 1];
          const double dt = t1 - t0, u2 = u * u, u3 = u2 * u;
          v[i] = (2 * u3 - 3 * u2 + 1) * a.rotation + (u3 - 2 * u2 + u) * dt * a.out_tangent +
                 (-2 * u3 + 3 * u2) * b.rotation + (u3 - u2) * dt * b.in_tangent;
        } else {
          v[i] = value(t);
        }
      }
      // The segment's angles less the turns of its start (the fit is linear: only A moves).
      const Vec4 turns = quaternion_ ? Vec4::Zero() : Turns(v[0]);
      for (Vec4& x : v) x -= turns;
      s.turns = ToFloat4(turns);
      FitCubic(v, s.rows);
    }
    segments_.push_back(s);
  }
}

uint32_t CompiledTrack::Find(double t, uint32_t cursor) const {
  const uint32_t n = static_cast<uint32_t>(segments_.size());
  if (cursor < n && times_[cursor] <= t && t < times_[cursor + 1]) return cursor;
  if (cursor + 1 < n && times_[cursor + 1] <= t && t < times_[cursor + 2]) return cursor + 1;
  // The last key at or before t (t is inside the keys here).
  const auto after = std::upper_bound(times_.begin(), times_.end(), t);
  return static_cast<uint32_t>(after - times_.begin()) - 1;
}

Float4 CompiledTrack::Evaluate(const Segment& s, double u) const {
  const float x = static_cast<float>(u);
  switch (s.kind) {
    case Kind::kCubic:
      return s.rows[0] + x * (s.rows[1] + x * (s.rows[2] + x * s.rows[3]));
    case Kind::kQuaternionCubic:
      return Normalised(s.rows[0] + x * (s.rows[1] + x * (s.rows[2] + x * s.rows[3])));
    case Kind::kSlerp: {
      const float theta = s.rows[2][0];
      if (theta < 1e-3f) return Normalised(s.rows[0] + x * (s.rows[1] - s.rows[0]));
      // Unit keys slerp to a unit quaternion (to float rounding): no renormalising needed.
      const float inverse_sin = s.rows[2][1];
      return (SinOnQuarter((1 - x) * theta) * inverse_sin) * s.rows[0] +
             (SinOnQuarter(x * theta) * inverse_sin) * s.rows[1];
    }
    case Kind::kReference:
      break;
  }
  assert(false && "a reference segment is sampled by Reference()");
  return Float4{};
}

Vec4 CompiledTrack::Reference(uint32_t k, double t) const {
  size_t hint = k;  // the segment is known: the reference finds it in O(1)
  const Vec3 angles = SampleTrack(reference_, t, &hint);
  return Vec4(angles.x(), angles.y(), angles.z(), 0);
}

Float4 CompiledTrack::SampleAnywhere(double t, uint32_t* cursor) const {
  if (times_.empty()) return quaternion_ ? Float4{0, 0, 0, 1} : Float4{};
  if (!(t > times_.front())) return first_ + first_turns_;  // also catches NaN t
  if (t >= times_.back()) return last_ + last_turns_;
  const uint32_t k = Find(t, *cursor);
  *cursor = k;
  return SampleSegment(k, t);
}

Float4 CompiledTrack::SampleSegment(uint32_t k, double t) const {
  const Segment& s = segments_[k];
  if (s.kind == Kind::kReference) return ToFloat4(Reference(k, t));
  return Evaluate(s, (t - times_[k]) * s.inverse_duration) + s.turns;
}

Float4 CompiledTrack::Sample(double t, uint32_t* cursor, Float4* turns) const {
  *turns = Float4{};
  if (times_.empty()) return quaternion_ ? Float4{0, 0, 0, 1} : Float4{};
  if (!(t > times_.front())) {  // also catches NaN t
    *turns = first_turns_;
    return first_;
  }
  if (t >= times_.back()) {
    *turns = last_turns_;
    return last_;
  }
  const uint32_t k = Find(t, *cursor);
  *cursor = k;
  const Segment& s = segments_[k];
  if (s.kind == Kind::kReference) {
    const Vec4 v = Reference(k, t), n = Turns(v);
    *turns = ToFloat4(n);
    return ToFloat4(Vec4(v - n));
  }
  *turns = s.turns;
  return Evaluate(s, (t - times_[k]) * s.inverse_duration);
}

}  // namespace marionette::animation
