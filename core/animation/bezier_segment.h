// A cubic Bézier segment of one animation channel, as in Blender's F-curves: two keys and the
// handles between them, each a (time, value) point, seconds and degrees. The curve is
//   P(s) = (1−s)³ P0 + 3(1−s)² s H0 + 3(1−s) s² H1 + s³ P1,  s in [0, 1],
// where H0 is the first key's out-handle and H1 the second key's in-handle. Handle times are
// kept within [t0, t1] (MonotoneInTime), so time rises with s and every time has one value.
#pragma once

#include <cstddef>
#include <vector>

namespace marionette::animation {

struct CurvePoint {
  double time = 0.0;   // seconds
  double value = 0.0;  // degrees
};

struct BezierSegment {
  CurvePoint p0, h0, h1, p1;  // key, its out-handle, the next key's in-handle, the next key
};

// `segment` with its handle times clamped into [p0.time, p1.time], each handle moved along its
// line from its key so the curve keeps its tangent directions. Handles within the span are enough
// for time to rise with s (the derivative's Bernstein coefficients a, b, c have b ≥ −√(ac)).
BezierSegment MonotoneInTime(const BezierSegment& segment);

// The s in [0, 1] where the segment's time is t (t clamped to [t0, t1]): the root of the time
// cubic, to rounding (no fixed steps): directly when the handles sit at the thirds of the span
// (time linear in s), else by Newton's method safeguarded with bisection on the increasing cubic
// (a bracket that every step narrows), from the linear guess. The segment must be MonotoneInTime
// and p0.time < p1.time.
double ParameterAtTime(const BezierSegment& segment, double t);

// The value at time t: the segment at ParameterAtTime(t); p0's value before t0, p1's after t1.
double SampleBezier(const BezierSegment& segment, double t);

// The slope of an auto-clamped handle at the middle of three keys (times t0 < t1 < t2, values
// v0, v1, v2): the slope through the neighbours, zero at an extremum, limited to three times the
// smaller neighbouring segment slope. AutoClampedSlopes applies it to every interior key.
double AutoClampedSlope(double t0, double v0, double t1, double v1, double t2, double v2);

// The segment's value at parameter s in [0, 1] (not time: see ParameterAtTime).
double BezierValueAt(const BezierSegment& segment, double s);

// Auto-clamped tangents (Blender's default for new keys), degrees per second, one per key of
// strictly increasing `times` with `values`: the slope through the neighbours, zero at a local
// extremum and at the ends, and limited so that handles one third of each segment long stay
// within the values of the segment's keys. So the curve never overshoots a neighbouring key.
std::vector<double> AutoClampedSlopes(const std::vector<double>& times,
                                      const std::vector<double>& values);

// The segment between key k and k + 1 with handles one third of the segment long along
// `slopes` (AutoClampedSlopes or any other tangents).
BezierSegment SegmentFromSlopes(const std::vector<double>& times, const std::vector<double>& values,
                                const std::vector<double>& slopes, std::size_t k);

}  // namespace marionette::animation
