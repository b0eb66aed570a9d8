// Bézier segments of one channel: the exact time solve, against closed forms, and auto-clamped
// tangents that never overshoot.
#include "core/animation/bezier_segment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace marionette::animation {
namespace {

// With handle times at the thirds of [0, 3], time is 3s, so s = t/3 and the value is the plain
// cubic 3(1−s)²s·10 + 3(1−s)s²·(−5) + s³·4 (the first key's value is 0).
TEST(BezierSegment, EqualsTheClosedFormCubicAtFiveTimes) {
  const BezierSegment segment{{0, 0}, {1, 10}, {2, -5}, {3, 4}};
  for (const double t : {0.3, 0.9, 1.5, 2.25, 2.7}) {
    const double s = t / 3;
    const double expected =
        3 * (1 - s) * (1 - s) * s * 10 + 3 * (1 - s) * s * s * -5 + s * s * s * 4;
    EXPECT_NEAR(ParameterAtTime(segment, t), s, 1e-14) << t;
    EXPECT_NEAR(SampleBezier(segment, t), expected, 1e-12) << t;
  }
}

// Handles far from the thirds make time a true cubic in s: the solved s gives back t exactly.
TEST(BezierSegment, SolvesTheTimeCubicExactly) {
  const BezierSegment segment{{1, 0}, {1.2, 5}, {3.9, 5}, {4, 0}};
  double previous = -1;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 1 + 3.0 * i / 1000;
    const double s = ParameterAtTime(segment, t);
    const double time = std::pow(1 - s, 3) * 1 + 3 * std::pow(1 - s, 2) * s * 1.2 +
                        3 * (1 - s) * s * s * 3.9 + s * s * s * 4;
    ASSERT_NEAR(time, t, 1e-12) << "t = " << t;
    ASSERT_GE(s, previous);  // s rises with t
    previous = s;
  }
}

// Vector handles (each a third of the way toward the other key) draw the straight line.
TEST(BezierSegment, HandlesOnTheChordGiveAStraightLine) {
  const BezierSegment segment{{0.5, 10}, {1, 4}, {1.5, -2}, {2, -8}};
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.5 + 1.5 * i / 20;
    EXPECT_NEAR(SampleBezier(segment, t), 10 - 12 * (t - 0.5), 1e-12) << t;
  }
}

TEST(BezierSegment, ClampsOutsideTheKeys) {
  const BezierSegment segment{{1, 2}, {1.5, 9}, {2, 9}, {3, 7}};
  EXPECT_EQ(SampleBezier(segment, 0.0), 2.0);
  EXPECT_EQ(SampleBezier(segment, 5.0), 7.0);
  EXPECT_EQ(SampleBezier(segment, std::nan("")), 2.0);
}

// A handle beyond the next key is pulled back along its own line into the segment's time span.
TEST(BezierSegment, MonotoneInTimeKeepsTheTangentDirection) {
  const BezierSegment wild{{0, 0}, {4, 8}, {-1, 3}, {2, 1}};
  const BezierSegment tame = MonotoneInTime(wild);
  EXPECT_NEAR(tame.h0.time, 2.0, 1e-15);
  EXPECT_NEAR(tame.h0.value, 4.0, 1e-15);  // halfway along (0, 0) -> (4, 8)
  EXPECT_NEAR(tame.h1.time, 0.0, 1e-15);
  EXPECT_NEAR(tame.h1.value, 1 + (3 - 1) * (2.0 / 3.0), 1e-15);  // 2/3 along (2, 1) -> (-1, 3)
  for (int i = 0; i <= 100; ++i) {  // and time rises with s: one value per time
    EXPECT_GE(ParameterAtTime(tame, 0.02 * i), ParameterAtTime(tame, 0.02 * std::max(0, i - 1)));
  }
}

TEST(AutoClampedSlopes, FlatAtExtremaAndEndsAndThroughTheNeighboursElsewhere) {
  const std::vector<double> times = {0, 1, 2, 3, 4}, values = {0, 10, 12, 14, 0};
  const std::vector<double> slopes = AutoClampedSlopes(times, values);
  EXPECT_EQ(slopes[0], 0.0);
  EXPECT_EQ(slopes[4], 0.0);
  EXPECT_EQ(slopes[3], 0.0);           // 14 is a maximum
  EXPECT_NEAR(slopes[2], 2.0, 1e-15);  // (14 − 10) / 2, within 3 · min(2, 2)
  EXPECT_NEAR(slopes[1], 6.0, 1e-15);  // (12 − 0) / 2 = 6, within 3 · min(10, 2) = 6
}

// Property: over 10,000 random key sets, the auto-clamped curve stays within the values of the
// keys of each segment.
TEST(AutoClampedSlopes, NeverOvershootsTheNeighbouringKeys) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> gap(0.01, 2.0), value(-180.0, 180.0);
  std::uniform_int_distribution<int> count(2, 8);
  for (int trial = 0; trial < 10000; ++trial) {
    std::vector<double> times = {0}, values = {value(rng)};
    for (int k = 1, n = count(rng); k < n; ++k) {
      times.push_back(times.back() + gap(rng));
      values.push_back(trial % 3 == 0 ? values.back() + value(rng) / 20 : value(rng));
    }
    const std::vector<double> slopes = AutoClampedSlopes(times, values);
    for (size_t k = 0; k + 1 < times.size(); ++k) {
      const BezierSegment segment = SegmentFromSlopes(times, values, slopes, k);
      const double lo = std::min(values[k], values[k + 1]) - 1e-9;
      const double hi = std::max(values[k], values[k + 1]) + 1e-9;
      for (int i = 0; i <= 40; ++i) {
        const double t = times[k] + (times[k + 1] - times[k]) * i / 40;
        const double v = SampleBezier(segment, t);
        ASSERT_GE(v, lo) << "trial " << trial << " segment " << k << " t " << t;
        ASSERT_LE(v, hi) << "trial " << trial << " segment " << k << " t " << t;
      }
    }
  }
}

}  // namespace
}  // namespace marionette::animation
