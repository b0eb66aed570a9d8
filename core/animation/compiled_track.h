// CompiledTrack: a track compiled once (at load and after each edit) for fast float sampling, the
// kernel beside SampleTrack (sample_track.h), which stays the double reference.
//
// Layout: the key times (double, so a long clip keeps its timing) in one array and, per segment,
// 1 / its duration and four 4-lane float rows in another. An angle segment that is a cubic in
// its local time u = (t − t_k) / (t_{k+1} − t_k) ∈ [0, 1] (Catmull-Rom, linear, step, and Bézier
// whose handles sit at the thirds of the segment in time: every computed handle type) stores its
// polynomial's coefficients by power, lanes θ1 θ2 θ3: value = A + u (B + u (C + u D)), three
// 4-lane multiply-adds for the three channels. The coefficients are fitted in double to the
// reference sampler's values at u = 0, ⅓, ⅔, 1 (a cubic is exactly determined by four values),
// so there is one definition of each curve, the reference's. Other Bézier segments (aligned or
// free handles off the thirds: the time cubic must be solved) are sampled by the reference.
// A quaternion segment stores its unit keys (shortest path, for slerp) or, for glTF's cubic
// spline, its polynomial by power, renormalised after evaluation; slerp uses the sine of angles
// within [0, π/2] by a polynomial (relative error below 1e-7), and unit keys slerp to a unit
// quaternion without renormalising.
//
// Sampling follows SampleTrack's rules: clamped to the end keys outside them, segment k on
// [t_k, t_{k+1}). A cursor (the segment of the last sample) makes playback O(1) per sample;
// a time far from it is found by binary search, as SampleTrack finds it.
//
// Precision: angles within 1e-6 × (1° + the largest |key angle|) of SampleTrack (degrees, per
// channel); quaternions within 1e-6 per component of SampleTrackRotation.
#pragma once

#include <cstdint>
#include <vector>

#include "core/animation/track.h"
#include "core/base/affine_f.h"

namespace marionette::animation {

class CompiledTrack {
 public:
  CompiledTrack() = default;
  explicit CompiledTrack(const Track& track);

  bool quaternion() const { return quaternion_; }
  bool empty() const { return times_.empty(); }

  // The value at t: angle tracks (θ1, θ2, θ3, 0) in degrees; quaternion tracks the unit rotation
  // (x, y, z, w). A track without keys gives 0 (angles) or the identity. *cursor: the segment of
  // the previous sample (0 at first); it is updated.
  Float4 Sample(double t, uint32_t* cursor) const;
  // The same split for rotations: returns the angles less their whole turns (multiples of 360°
  // per channel, written to *turns; within ±180° at a segment's start), which float holds to
  // 1e-5° however far the keys wind; the angle is the sum. Quaternion tracks: *turns is 0.
  Float4 Sample(double t, uint32_t* cursor, Float4* turns) const;

 private:
  enum class Kind : uint8_t { kCubic, kSlerp, kQuaternionCubic, kReference };
  struct Segment {
    double inverse_duration = 0;
    Float4 rows[4] = {};  // kCubic, kQuaternionCubic: A B C D; kSlerp: q0, q1, (θ, 1/sin θ)
    Float4 turns = {};    // angle segments: the whole turns taken out of A (or the step value)
    Kind kind = Kind::kCubic;
  };

  // Sample() in segment k (t inside it), and anywhere else.
  Float4 SampleSegment(uint32_t k, double t) const;
  Float4 SampleAnywhere(double t, uint32_t* cursor) const;
  uint32_t Find(double t, uint32_t cursor) const;
  // Segment s (not kReference) at u ∈ [0, 1]: angles less s.turns, or the quaternion.
  Float4 Evaluate(const Segment& s, double u) const;
  // The reference sampler's angles in segment k at t (a kReference segment), in double.
  Vec4 Reference(uint32_t k, double t) const;

  bool quaternion_ = false;
  std::vector<double> times_;      // #keys
  std::vector<Segment> segments_;  // #keys − 1
  Float4 first_{}, last_{};        // the end keys' values, less their turns
  Float4 first_turns_{}, last_turns_{};
  Track reference_;  // kept only when a segment is kReference
};

// Inline for playback: t in the cursor's segment goes straight to SampleSegment (no end checks,
// no search), other times to SampleAnywhere. The arithmetic stays out of line, so every caller
// gets the same bits whatever its translation unit's floating-point contraction.
inline Float4 CompiledTrack::Sample(double t, uint32_t* cursor) const {
  const uint32_t k = *cursor;
  if (k + 1 < times_.size() && times_[k] <= t && t < times_[k + 1]) {  // false for a NaN t
    return SampleSegment(k, t);
  }
  return SampleAnywhere(t, cursor);
}

}  // namespace marionette::animation
