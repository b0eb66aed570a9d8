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

// Splits the segment a → b at its worst inner check, and the halves in turn, while it strays
// beyond tolerance (down to segments of 2 min_segment); every check made goes into *pool.
void Split(const Check& a, const Check& b, const AdaptiveCurve& curve, double tolerance, int checks,
           double min_segment, std::vector<Check>* pool) {
  if (b.t - a.t < 2 * min_segment) return;
  std::vector<Check> local;
  const Check* worst = nullptr;
  const double e = SegmentError(a.t, a.exact, b.t, b.exact, curve, checks, &local, &worst);
  const Check middle = worst != nullptr ? *worst : a;
  pool->insert(pool->end(), local.begin(), local.end());
  if (e <= tolerance || worst == nullptr) return;
  Split(a, middle, curve, tolerance, checks, min_segment, pool);
  Split(middle, b, curve, tolerance, checks, min_segment, pool);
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
  size_t good = i + 1, span = 2;  // the next candidate: the shortest segment there is
  size_t bad = last + 1;          // the first end known not to fit (past the last: none yet)
  while (good < last) {
    const size_t j = std::min(i + span, last);
    if (!Fits(keys, i, j, curve, tolerance, checks)) {
      bad = j;
      break;
    }
    good = j;
    span *= 2;
  }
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
  // Every point of the curve the splits look at (the start keys and the checks) is a candidate
  // key; the drop keeps the fewest of them it can reach in straight segments.
  std::vector<Check> starts;
  for (double t : start) starts.push_back({t, curve.value(t)});
  std::vector<Check> pool = starts;
  for (size_t k = 0; k + 1 < starts.size(); ++k) {
    Split(starts[k], starts[k + 1], curve, tolerance, checks, min_segment, &pool);
  }
  std::sort(pool.begin(), pool.end(), [](const Check& x, const Check& y) { return x.t < y.t; });
  AdaptiveKeys keys;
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
