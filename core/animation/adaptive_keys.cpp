#include "core/animation/adaptive_keys.h"

#include <algorithm>
#include <cassert>

namespace marionette::animation {
namespace {

struct Check {
  double t;
  Eigen::VectorXd exact;
};

// The largest error of the segment (a, va) → (b, vb) at `checks` evenly spaced inner times,
// each also added to *pool; *at gets the worst one.
double SegmentError(double a, const Eigen::VectorXd& va, double b, const Eigen::VectorXd& vb,
                    const AdaptiveCurve& curve, int checks, std::vector<Check>* pool,
                    const Check** at) {
  double worst = 0;
  *at = nullptr;
  const size_t first = pool->size();
  for (int c = 1; c <= checks; ++c) {
    const double t = a + (b - a) * c / (checks + 1);
    pool->push_back({t, curve.value(t)});
  }
  for (size_t i = first; i < pool->size(); ++i) {
    const Check& c = (*pool)[i];
    const double e = curve.error(curve.lerp(va, vb, (c.t - a) / (b - a)), c.exact);
    if (e > worst) {
      worst = e;
      *at = &c;
    }
  }
  return worst;
}

// Splits every segment at its worst inner check until each is within tolerance (or shorter than
// 2 min_segment); the checks made go into *pool.
void Insert(const AdaptiveCurve& curve, double tolerance, int checks, double min_segment,
            std::vector<Check>* pool, AdaptiveKeys* keys) {
  for (size_t k = 0; k + 1 < keys->times.size();) {
    const double a = keys->times[k], b = keys->times[k + 1];
    const Check* worst = nullptr;
    std::vector<Check> local;
    const double e = b - a < 2 * min_segment
                         ? 0
                         : SegmentError(a, keys->values[k], b, keys->values[k + 1], curve, checks,
                                        &local, &worst);
    if (e > tolerance && worst != nullptr) {
      const Check split = *worst;
      keys->times.insert(keys->times.begin() + static_cast<long>(k) + 1, split.t);
      keys->values.insert(keys->values.begin() + static_cast<long>(k) + 1, split.exact);
    } else {
      ++k;
    }
    pool->insert(pool->end(), local.begin(), local.end());
  }
}

// Whether the segment from key i straight to key j (i < j) keeps the keys between them and
// `checks` fresh points within tolerance.
bool Fits(const AdaptiveKeys& keys, size_t i, size_t j, const AdaptiveCurve& curve,
          double tolerance, int checks) {
  const double a = keys.times[i], b = keys.times[j];
  const Eigen::VectorXd &va = keys.values[i], &vb = keys.values[j];
  for (size_t k = i + 1; k < j; ++k) {
    const double s = (keys.times[k] - a) / (b - a);
    if (curve.error(curve.lerp(va, vb, s), keys.values[k]) > tolerance) return false;
  }
  std::vector<Check> fresh;
  const Check* unused = nullptr;
  return SegmentError(a, va, b, vb, curve, checks, &fresh, &unused) <= tolerance;
}

// The farthest key j > i that key i reaches in one segment (Fits): the span doubles while it
// fits, then a binary search between the last span that fits and the first that does not.
size_t Reach(const AdaptiveKeys& keys, size_t i, const AdaptiveCurve& curve, double tolerance,
             int checks) {
  const size_t last = keys.times.size() - 1;
  size_t good = i + 1, span = 2;
  while (good < last) {
    const size_t j = std::min(i + span, last);
    if (!Fits(keys, i, j, curve, tolerance, checks)) break;
    good = j;
    span *= 2;
  }
  size_t bad = std::min(i + span, last) + 1;  // the first span known not to fit (or past the end)
  if (good == last) return last;
  while (bad - good > 1) {
    const size_t mid = good + (bad - good) / 2;
    if (Fits(keys, i, mid, curve, tolerance, checks)) {
      good = mid;
    } else {
      bad = mid;
    }
  }
  return good;
}

// The keys a chain of longest reaches from the first key keeps (the first and last always).
void Drop(const AdaptiveCurve& curve, double tolerance, int checks, AdaptiveKeys* keys) {
  AdaptiveKeys kept;
  for (size_t i = 0;;) {
    kept.times.push_back(keys->times[i]);
    kept.values.push_back(keys->values[i]);
    if (i + 1 >= keys->times.size()) break;
    i = Reach(*keys, i, curve, tolerance, checks);
  }
  keys->times = std::move(kept.times);
  keys->values = std::move(kept.values);
}

}  // namespace

AdaptiveKeys FitAdaptiveKeys(const std::vector<double>& start, const AdaptiveCurve& curve,
                             double tolerance, int checks, double min_segment) {
  assert(!start.empty() && "at least one start time");
  AdaptiveKeys keys;
  keys.times = start;
  for (double t : start) keys.values.push_back(curve.value(t));
  std::vector<Check> pool;
  Insert(curve, tolerance, checks, min_segment, &pool, &keys);
  // Every point of the curve known (the keys and the checks) is a candidate key; the drop keeps
  // the fewest of them it can reach in straight segments.
  for (size_t k = 0; k < keys.times.size(); ++k) pool.push_back({keys.times[k], keys.values[k]});
  std::sort(pool.begin(), pool.end(), [](const Check& x, const Check& y) { return x.t < y.t; });
  keys.times.clear();
  keys.values.clear();
  for (const Check& c : pool) {
    if (!keys.times.empty() && c.t <= keys.times.back()) continue;
    keys.times.push_back(c.t);
    keys.values.push_back(c.exact);
  }
  Drop(curve, tolerance, checks, &keys);
  for (size_t k = 0; k + 1 < keys.times.size(); ++k) {
    std::vector<Check> final_checks;
    const Check* unused = nullptr;
    keys.worst = std::max(keys.worst,
                          SegmentError(keys.times[k], keys.values[k], keys.times[k + 1],
                                       keys.values[k + 1], curve, checks, &final_checks, &unused));
  }
  return keys;
}

}  // namespace marionette::animation
