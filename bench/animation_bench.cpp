// Catmull-Rom sampling throughput (DESIGN §2): a clip of 64 bones × 30 keys at non-uniform times,
// one thread. Forward playback (t advancing by 1/60 s, the hinted SampleTrack, all 64 bones per
// frame) and random seek (scrubbing: an independent random t per sample). docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/animation/catmull_rom.h"
#include "core/animation/sample_track.h"
#include "core/animation/track.h"
#include "core/base/math_types.h"

namespace marionette {
namespace {

constexpr int kBones = 64;
constexpr int kKeys = 30;
constexpr double kDuration = 6.0;  // seconds; every track's keys span [0, kDuration]
constexpr double kFrame = 1.0 / 60.0;
constexpr int kSeekSamples = 1 << 16;

// Per track: key intervals uniform in [0.5, 1.5] (relative), scaled so the keys span
// [0, kDuration]; angles uniform in [-180, 180) degrees; Catmull-Rom everywhere.
animation::Clip MakeClip() {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> interval(0.5, 1.5);
  std::uniform_real_distribution<double> degrees(-180.0, 180.0);
  animation::Clip clip;
  for (int b = 0; b < kBones; ++b) {
    animation::Track track;
    track.bone = b;
    std::vector<double> times(kKeys, 0.0);
    for (int k = 1; k < kKeys; ++k) times[k] = times[k - 1] + interval(rng);
    for (int k = 0; k < kKeys; ++k) {
      animation::Key key;
      key.time = times[k] * (kDuration / times[kKeys - 1]);
      key.xzx = Vec3(degrees(rng), degrees(rng), degrees(rng));
      track.keys.push_back(key);
    }
    track.keys.back().time = kDuration;
    clip.tracks.push_back(track);
  }
  return clip;
}

const animation::Clip& Clip() {
  static const animation::Clip kClip = MakeClip();
  return kClip;
}

// Playback: one iteration plays the clip once, frame by frame, each track with its own hint.
void BM_SamplePlayback(benchmark::State& state) {
  const animation::Clip& clip = Clip();
  const int frames = static_cast<int>(kDuration / kFrame) + 1;
  double difference = 0.0;  // hinted against plain sampling over one playback
  std::vector<size_t> check_hints(kBones, 0);
  for (int f = 0; f < frames; ++f) {
    for (size_t b = 0; b < kBones; ++b) {
      const animation::Track& track = clip.tracks[b];
      const Vec3 error = animation::SampleTrack(track, f * kFrame, &check_hints[b]) -
                         animation::SampleTrack(track, f * kFrame);
      difference = std::max(difference, error.cwiseAbs().maxCoeff());
    }
  }
  state.counters["max_diff_vs_plain"] = difference;
  if (!(difference <= 1e-12)) state.SkipWithError("hinted sampling differs from plain sampling");
  std::vector<Vec3> xzx(kBones);
  for (auto _ : state) {
    std::vector<size_t> hints(kBones, 0);
    for (int f = 0; f < frames; ++f) {
      const double t = f * kFrame;
      for (int b = 0; b < kBones; ++b) {
        xzx[static_cast<size_t>(b)] = animation::SampleTrack(clip.tracks[static_cast<size_t>(b)], t,
                                                             &hints[static_cast<size_t>(b)]);
      }
      benchmark::DoNotOptimize(xzx.data());
      benchmark::ClobberMemory();
    }
  }
  state.SetItemsProcessed(state.iterations() * frames * kBones);
}

// Reference for a Catmull-Rom track at t inside its keys: the segment by std::upper_bound, then
// CatmullRomSegment.
Vec3 ReferenceSample(const animation::Track& track, double t) {
  const auto after =
      std::upper_bound(track.keys.begin(), track.keys.end(), t,
                       [](double time, const animation::Key& key) { return time < key.time; });
  const size_t k = static_cast<size_t>(after - track.keys.begin()) - 1;
  return animation::CatmullRomSegment(track.keys, k, t);
}

// Scrubbing: every sample has its own random time in [0, kDuration] and no hint.
void BM_SampleRandomSeek(benchmark::State& state) {
  const animation::Clip& clip = Clip();
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> time(0.0, kDuration);
  std::vector<double> times(kSeekSamples);
  for (double& t : times) t = time(rng);
  double difference = 0.0;
  for (int i = 0; i < kSeekSamples; ++i) {
    const animation::Track& track = clip.tracks[static_cast<size_t>(i % kBones)];
    const double t = times[static_cast<size_t>(i)];
    const Vec3 error = animation::SampleTrack(track, t) - ReferenceSample(track, t);
    difference = std::max(difference, error.cwiseAbs().maxCoeff());
  }
  state.counters["max_diff_vs_reference"] = difference;
  if (!(difference <= 1e-12)) state.SkipWithError("SampleTrack differs from the reference");
  std::vector<Vec3> xzx(kBones);
  for (auto _ : state) {
    for (int i = 0; i < kSeekSamples; ++i) {
      const size_t b = static_cast<size_t>(i % kBones);
      xzx[b] = animation::SampleTrack(clip.tracks[b], times[static_cast<size_t>(i)]);
    }
    benchmark::DoNotOptimize(xzx.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kSeekSamples);
}

BENCHMARK(BM_SamplePlayback);
BENCHMARK(BM_SampleRandomSeek);

}  // namespace
}  // namespace marionette

BENCHMARK_MAIN();
