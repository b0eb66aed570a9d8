// Keys placed adaptively for a curve sampled from any evaluation (ozz-animation's keyframe
// optimiser, extended with insertion): where linear interpolation between two keys strays from
// the curve by more than a tolerance, at sub-frame check times, a key is inserted at the worst
// check; then, among the keys and the checked points, each segment from the first key on goes as
// far as it can while every point under it stays within the tolerance.
#pragma once

#include <functional>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::animation {

// The curve: value(t) at time t (seconds); lerp(a, b, s) the interpolation between two keys'
// values at s ∈ [0, 1] (linear, slerp, ...); error(approx, exact) a distance (rest-space units).
struct AdaptiveCurve {
  std::function<Eigen::VectorXd(double)> value;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&, double)> lerp;
  std::function<double(const Eigen::VectorXd&, const Eigen::VectorXd&)> error;
};

struct AdaptiveKeys {
  std::vector<double> times;  // strictly increasing, the first and last of the start times kept
  std::vector<Eigen::VectorXd> values;  // value(t) at each time
  double worst = 0;                     // the largest error at the check times
};

// Keys from `start` (strictly increasing times, at least one: the frame bake) that keep the
// interpolated curve within `tolerance` of value(t) at `checks` evenly spaced times inside every
// segment: a segment that strays is split at its worst check (down to segments of `min_segment`
// seconds, below which the error is what it is); then every point known (the keys and the
// checks made) is a candidate, and from the first key on, each segment goes to the farthest
// candidate j whose straight segment from key i keeps the candidates between them and `checks`
// new points inside it within tolerance (j found by doubling the span, then bisecting); the
// candidates between are dropped.
// AdaptiveKeys::worst is the largest error at `checks` times inside each final segment.
AdaptiveKeys FitAdaptiveKeys(const std::vector<double>& start, const AdaptiveCurve& curve,
                             double tolerance, int checks = 8, double min_segment = 1e-4);

}  // namespace marionette::animation
