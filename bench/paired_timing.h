// Paired timing: the speed-up of a fast kernel over its baseline, both run in the same benchmark
// loop, alternately, so the noise of a shared machine (its speed here drifts by 2× within
// minutes) falls on both alike. Each iteration calls each side twice and times the second call
// with steady_clock (the first brings its data back into the caches the other side used, as
// repeated runs of one kernel have it), the sides in alternating order; the counters are the
// summed times' ratio and each side's items per second.
// Ratios, not absolute speeds, are what docs/PERFORMANCE.md compares.
#pragma once

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>

namespace marionette::bench {

// Runs `baseline()` and `fast()` once per iteration; `items` per call (vertices, joints, samples).
// Counters: speedup = Σ baseline time / Σ fast time; baseline_per_s and fast_per_s.
template <class Baseline, class Fast>
void RunPaired(benchmark::State& state, std::int64_t items, Baseline baseline, Fast fast) {
  using Clock = std::chrono::steady_clock;
  double baseline_seconds = 0, fast_seconds = 0;
  bool fast_first = false;
  const auto timed = [](auto& call) {
    call();  // warm
    const Clock::time_point start = Clock::now();
    call();
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  for (auto _ : state) {
    if (fast_first) {
      fast_seconds += timed(fast);
      baseline_seconds += timed(baseline);
    } else {
      baseline_seconds += timed(baseline);
      fast_seconds += timed(fast);
    }
    fast_first = !fast_first;
  }
  const double calls = static_cast<double>(state.iterations());
  state.counters["speedup"] = fast_seconds > 0 ? baseline_seconds / fast_seconds : 0;
  state.counters["baseline_per_s"] = baseline_seconds > 0 ? calls * items / baseline_seconds : 0;
  state.counters["fast_per_s"] = fast_seconds > 0 ? calls * items / fast_seconds : 0;
}

}  // namespace marionette::bench
