#include "core/animation/adaptive_keys.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace marionette::animation {
namespace {

// A scalar curve, linear interpolation, absolute error.
AdaptiveCurve Scalar(std::function<double(double)> f) {
  AdaptiveCurve curve;
  curve.value = [f](double t) { return Eigen::VectorXd::Constant(1, f(t)); };
  curve.lerp = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double s) {
    return Eigen::VectorXd(a + s * (b - a));
  };
  curve.error = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm(); };
  return curve;
}

std::vector<double> Frames(int count, double fps) {
  std::vector<double> times;
  for (int f = 0; f < count; ++f) times.push_back(f / fps);
  return times;
}

// The keys' linear interpolation at t.
double Interpolate(const AdaptiveKeys& keys, double t) {
  const auto right = std::upper_bound(keys.times.begin(), keys.times.end(), t);
  if (right == keys.times.begin()) return keys.values.front()[0];
  if (right == keys.times.end()) return keys.values.back()[0];
  const size_t k = static_cast<size_t>(right - keys.times.begin()) - 1;
  const double s = (t - keys.times[k]) / (keys.times[k + 1] - keys.times[k]);
  return keys.values[k][0] + s * (keys.values[k + 1][0] - keys.values[k][0]);
}

// A straight line needs only its end keys: every frame key between them is dropped.
TEST(FitAdaptiveKeys, AStraightLineKeepsItsEnds) {
  const AdaptiveKeys keys =
      FitAdaptiveKeys(Frames(49, 24), Scalar([](double t) { return 3 * t - 1; }), 1e-9);
  EXPECT_EQ(keys.times, (std::vector<double>{0.0, 2.0}));
  EXPECT_LE(keys.worst, 1e-12);
}

// A fast sine between sparse frames: keys are inserted until the curve is within the tolerance
// everywhere (checked at 1,000 random times), and hardly more than the fewest keys on the curve
// can do: a chord of length h strays by h² |f''| / 8, so at best ∫ sqrt(|f''| / (8 tolerance)) dt
// segments (about 480 here).
TEST(FitAdaptiveKeys, ACurveBetweenSparseFramesGetsKeysUntilItIsWithinTheTolerance) {
  const auto f = [](double t) { return std::sin(9 * t) + 0.3 * t * t; };
  const double tolerance = 1e-4;
  const AdaptiveKeys keys = FitAdaptiveKeys(Frames(5, 2), Scalar(f), tolerance);
  EXPECT_GT(keys.times.size(), 5u);
  EXPECT_LE(keys.worst, tolerance);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> time(0, 2);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const double t = time(rng);
    worst = std::max(worst, std::abs(Interpolate(keys, t) - f(t)));
  }
  std::printf("sine: %zu keys, worst %.3g at 1000 random times (tolerance %g)\n", keys.times.size(),
              worst, tolerance);
  EXPECT_LE(worst, 1.5 * tolerance);  // between the checks a little more
  double fewest = 0;
  for (double t = 0.0005; t < 2; t += 0.001) {
    fewest += std::sqrt(std::abs(-81 * std::sin(9 * t) + 0.6) / (8 * tolerance)) * 0.001;
  }
  std::printf("the fewest keys on the curve: about %.0f\n", fewest);
  EXPECT_LT(static_cast<double>(keys.times.size()), 1.25 * fewest);
}

}  // namespace
}  // namespace marionette::animation
