// Catmull-Rom splines on non-uniform key times (DESIGN §2), per channel.
//
// Tangent m_k = (θ_{k+1} − θ_{k−1}) / (t_{k+1} − t_{k−1}) at interior keys; an end key uses the
// one-sided difference to its only neighbour. Between t_k and t_{k+1} with s = (t − t_k)/Δ,
// Δ = t_{k+1} − t_k: c = h00(s) θ_k + h10(s) Δ m_k + h01(s) θ_{k+1} + h11(s) Δ m_{k+1}.
#pragma once

#include <span>

#include "core/animation/track.h"

namespace marionette::animation {

// The tangent (degrees per second, per channel) at key k of `keys` (≥ 2 keys).
Vec3 CatmullRomTangent(std::span<const Key> keys, size_t k);

// The cubic Hermite value at s ∈ [0, 1] on an interval of length `delta` seconds, from values
// p0, p1 and tangents m0, m1 (per second).
Vec3 HermiteValue(double s, double delta, const Vec3& p0, const Vec3& m0, const Vec3& p1,
                  const Vec3& m1);

// The Catmull-Rom value in segment k (between keys k and k+1) at time t ∈ [t_k, t_{k+1}].
Vec3 CatmullRomSegment(std::span<const Key> keys, size_t k, double t);

}  // namespace marionette::animation
