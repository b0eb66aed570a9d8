#include "core/animation/bezier_segment.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace marionette::animation {
namespace {

// The cubic Bernstein form of one coordinate, as a s³ + b s² + c s + d.
struct Cubic {
  double a, b, c, d;
  double At(double s) const { return ((a * s + b) * s + c) * s + d; }
  double Slope(double s) const { return (3 * a * s + 2 * b) * s + c; }
};

Cubic PowerForm(double x0, double x1, double x2, double x3) {
  return {x3 - 3 * x2 + 3 * x1 - x0, 3 * x2 - 6 * x1 + 3 * x0, 3 * x1 - 3 * x0, x0};
}

// The s in [0, 1] where the increasing cubic `time` (time since t0 as a function of s) equals
// `target`: Newton's method from `guess`, kept inside a bracket that every step narrows, with a
// bisection whenever a Newton step would leave it (a flat spot, or a step too long). It stops
// when the residual is within the rounding of evaluating the cubic, or the bracket can narrow no
// further, so the root is found to rounding, whatever the handles.
double SolveIncreasing(const Cubic& time, double target, double guess, double tolerance) {
  double lo = 0.0, hi = 1.0, s = guess;
  for (int i = 0; i < 100; ++i) {
    const double f = time.At(s) - target;
    if (std::abs(f) <= tolerance) return s;
    (f > 0 ? hi : lo) = s;
    const double slope = time.Slope(s);
    double next = slope > 0 ? s - f / slope : lo - 1;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == s || hi - lo <= std::numeric_limits<double>::epsilon()) return s;
    s = next;
  }
  return s;
}

// `handle` moved toward `key` along their line until its time is within [lo, hi].
CurvePoint ClampHandle(const CurvePoint& key, const CurvePoint& handle, double lo, double hi) {
  const double dt = handle.time - key.time;
  const double limit = dt > 0 ? hi - key.time : key.time - lo;
  if (std::abs(dt) <= limit || dt == 0) return handle;
  const double f = limit / std::abs(dt);
  return {key.time + f * dt, key.value + f * (handle.value - key.value)};
}

}  // namespace

BezierSegment MonotoneInTime(const BezierSegment& segment) {
  BezierSegment out = segment;
  const double t0 = segment.p0.time, t1 = segment.p1.time;
  out.h0 = ClampHandle(segment.p0, segment.h0, t0, t1);
  out.h1 = ClampHandle(segment.p1, segment.h1, t0, t1);
  if (out.h0.time < t0) out.h0 = {t0, out.h0.value};  // a handle pointing backwards: flat
  if (out.h1.time > t1) out.h1 = {t1, out.h1.value};
  return out;
}

double ParameterAtTime(const BezierSegment& segment, double t) {
  const double t0 = segment.p0.time, t1 = segment.p1.time;
  assert(t0 < t1 && "a Bézier segment needs increasing key times");
  if (t <= t0) return 0;
  if (t >= t1) return 1;
  // In time since t0, so the coefficients carry the span's rounding rather than t's.
  const double span = t1 - t0;
  const Cubic time = PowerForm(0, segment.h0.time - t0, segment.h1.time - t0, span);
  // Handles at a third and two thirds of the span (every computed handle type) make time linear
  // in s: no cubic to solve. The tolerance is the rounding of the handle times themselves.
  const double rounding =
      8 * std::numeric_limits<double>::epsilon() * (std::abs(t0) + std::abs(t1));
  if (std::abs(time.a) <= rounding + 1e-14 * span && std::abs(time.b) <= rounding + 1e-14 * span) {
    return std::clamp((t - t0) / span, 0.0, 1.0);
  }
  // The residual's rounding: a few units in the last place of the largest term.
  const double tolerance = 4 * std::numeric_limits<double>::epsilon() * span;
  return SolveIncreasing(time, t - t0, std::clamp((t - t0) / span, 0.0, 1.0), tolerance);
}

double SampleBezier(const BezierSegment& segment, double t) {
  if (!(t > segment.p0.time)) return segment.p0.value;  // also NaN
  if (t >= segment.p1.time) return segment.p1.value;
  return BezierValueAt(segment, ParameterAtTime(segment, t));
}

double BezierValueAt(const BezierSegment& segment, double s) {
  return PowerForm(segment.p0.value, segment.h0.value, segment.h1.value, segment.p1.value).At(s);
}

double AutoClampedSlope(double t0, double v0, double t1, double v1, double t2, double v2) {
  const double before = (v1 - v0) / (t1 - t0);
  const double after = (v2 - v1) / (t2 - t1);
  if (before * after <= 0) return 0.0;  // an extremum (or flat): a flat tangent
  const double through = (v2 - v0) / (t2 - t0);
  // A handle a third of a segment long moves the value by slope · Δt / 3: at most the segment's
  // rise, so neither handle leaves the range of its segment's keys.
  const double limit = 3 * std::min(std::abs(before), std::abs(after));
  return std::copysign(std::min(std::abs(through), limit), through);
}

std::vector<double> AutoClampedSlopes(const std::vector<double>& times,
                                      const std::vector<double>& values) {
  assert(times.size() == values.size());
  const size_t n = times.size();
  std::vector<double> slopes(n, 0.0);
  for (size_t k = 1; k + 1 < n; ++k) {
    slopes[k] = AutoClampedSlope(times[k - 1], values[k - 1], times[k], values[k], times[k + 1],
                                 values[k + 1]);
  }
  return slopes;
}

BezierSegment SegmentFromSlopes(const std::vector<double>& times, const std::vector<double>& values,
                                const std::vector<double>& slopes, std::size_t k) {
  const double dt = (times[k + 1] - times[k]) / 3;
  return {{times[k], values[k]},
          {times[k] + dt, values[k] + slopes[k] * dt},
          {times[k + 1] - dt, values[k + 1] - slopes[k + 1] * dt},
          {times[k + 1], values[k + 1]}};
}

}  // namespace marionette::animation
