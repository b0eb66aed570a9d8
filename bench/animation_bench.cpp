// Keyframe sampling throughput (DESIGN §2): a clip of 64 bones × 30 keys at non-uniform times,
// one thread, sampled as Catmull-Rom, as Bézier with the default auto-clamped handles and as
// Bézier with free handles of random time extents. Forward playback (t advancing by 1/60 s, the
// hinted SampleTrack, all 64 bones per frame) and random seek (scrubbing: an independent random t
// per sample). docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "bench/paired_timing.h"
#include "core/animation/catmull_rom.h"
#include "core/animation/compiled_track.h"
#include "core/animation/key_handles.h"
#include "core/animation/sample_track.h"
#include "core/animation/track.h"
#include "core/base/affine_f.h"
#include "core/base/math_types.h"
#include "core/kinematics/euler_angles_to_rotations_f.h"
#include "core/kinematics/forward_kinematics.h"
#include "core/kinematics/forward_kinematics_f.h"
#include "core/kinematics/pose.h"
#include "core/rig/skeleton.h"

namespace marionette {
namespace {

constexpr int kBones = 64;
constexpr int kKeys = 30;
constexpr double kDuration = 6.0;  // seconds; every track's keys span [0, kDuration]
constexpr double kFrame = 1.0 / 60.0;
constexpr int kSeekSamples = 1 << 16;

// How the clip's segments are interpolated. The key times and angles are the same for all three.
enum class Curve {
  kCatmullRom,
  kBezierAutoClamped,  // kBezier keys with the default handles (auto-clamped on every side)
  kBezierFree,         // kBezier keys with free handles of random offsets on every side
};

// Per track: key intervals uniform in [0.5, 1.5] (relative), scaled so the keys span
// [0, kDuration]; angles uniform in [-180, 180) degrees. Free handles (from their own generator,
// so the keys do not change): per key and channel, the in-handle's dt uniform in [-span/2, 0]
// and the out-handle's in [0, span/2], span being the segment on that side (an end key's missing
// side takes the other side's), and dv uniform in [-60, 60] degrees; the channels' handle times
// differ, so every channel solves its own time cubic.
animation::Clip MakeClip(Curve curve) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> interval(0.5, 1.5);
  std::uniform_real_distribution<double> degrees(-180.0, 180.0);
  std::mt19937 handle_rng(4321);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> handle_degrees(-60.0, 60.0);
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
      if (curve != Curve::kCatmullRom) key.interpolation = animation::Interpolation::kBezier;
      track.keys.push_back(key);
    }
    track.keys.back().time = kDuration;
    if (curve == Curve::kBezierFree) {
      const std::vector<animation::Key>& keys = track.keys;
      for (size_t k = 0; k < keys.size(); ++k) {
        const double before = k > 0 ? keys[k].time - keys[k - 1].time : keys[1].time - keys[0].time;
        const double after =
            k + 1 < keys.size() ? keys[k + 1].time - keys[k].time : keys[k].time - keys[k - 1].time;
        for (animation::ChannelHandles& handles : track.keys[k].handles) {
          handles.in_type = animation::HandleType::kFree;
          handles.out_type = animation::HandleType::kFree;
          handles.in = {-unit(handle_rng) * before / 2, handle_degrees(handle_rng)};
          handles.out = {unit(handle_rng) * after / 2, handle_degrees(handle_rng)};
        }
      }
    }
    clip.tracks.push_back(track);
  }
  return clip;
}

const animation::Clip& Clip(Curve curve) {
  static const animation::Clip kCatmullRom = MakeClip(Curve::kCatmullRom);
  static const animation::Clip kBezierAutoClamped = MakeClip(Curve::kBezierAutoClamped);
  static const animation::Clip kBezierFree = MakeClip(Curve::kBezierFree);
  switch (curve) {
    case Curve::kCatmullRom:
      return kCatmullRom;
    case Curve::kBezierAutoClamped:
      return kBezierAutoClamped;
    case Curve::kBezierFree:
      break;
  }
  return kBezierFree;
}

// Playback: one iteration plays the clip once, frame by frame, each track with its own hint.
void BM_SamplePlayback(benchmark::State& state, Curve curve) {
  const animation::Clip& clip = Clip(curve);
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

// Reference for a track at t inside its keys: the segment by std::upper_bound, then
// CatmullRomSegment, or for a Bézier segment each channel's ChannelSegment through SampleBezier.
Vec3 ReferenceSample(const animation::Track& track, double t) {
  const auto after =
      std::upper_bound(track.keys.begin(), track.keys.end(), t,
                       [](double time, const animation::Key& key) { return time < key.time; });
  const size_t k = static_cast<size_t>(after - track.keys.begin()) - 1;
  if (track.keys[k].interpolation != animation::Interpolation::kBezier) {
    return animation::CatmullRomSegment(track.keys, k, t);
  }
  Vec3 value;
  for (int c = 0; c < 3; ++c) {
    value[c] = animation::SampleBezier(animation::ChannelSegment(track.keys, k, c), t);
  }
  return value;
}

// Scrubbing: every sample has its own random time in [0, kDuration] and no hint.
void BM_SampleRandomSeek(benchmark::State& state, Curve curve) {
  const animation::Clip& clip = Clip(curve);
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

// Quaternion tracks as glTF imports them: 64 tracks × 30 unit keys (random rotations up to 170°
// from the previous key) at the clip's key times, interpolated by slerp (glTF LINEAR).
const animation::Clip& QuaternionClip() {
  static const animation::Clip kClip = [] {
    animation::Clip clip = MakeClip(Curve::kCatmullRom);
    std::mt19937 rng(77);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (animation::Track& track : clip.tracks) {
      track.quaternion = true;
      Quat q = Quat::Identity();
      for (animation::Key& key : track.keys) {
        const Vec3 axis = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
        q = q * Quat(Eigen::AngleAxisd(3.0 * std::abs(unit(rng)), axis));
        key.rotation = Vec4(q.x(), q.y(), q.z(), q.w());
        key.interpolation = animation::Interpolation::kLinear;
      }
    }
    return clip;
  }();
  return kClip;
}

std::vector<animation::CompiledTrack> Compiled(const animation::Clip& clip) {
  std::vector<animation::CompiledTrack> tracks;
  for (const animation::Track& track : clip.tracks) tracks.emplace_back(track);
  return tracks;
}

// One playback through the compiled tracks, frame by frame, a cursor per track.
void PlayCompiled(const std::vector<animation::CompiledTrack>& compiled, int frames,
                  std::vector<Float4>* values) {
  std::vector<uint32_t> cursors(compiled.size(), 0);
  for (int f = 0; f < frames; ++f) {
    for (size_t b = 0; b < compiled.size(); ++b)
      (*values)[b] = compiled[b].Sample(f * kFrame, &cursors[b]);
    benchmark::DoNotOptimize(values->data());
  }
}

// Every track of `clip` at t by the hinted double SampleTrack (*hints: one per track) into *xzx.
void SampleHinted(const animation::Clip& clip, double t, std::vector<size_t>* hints,
                  std::vector<Vec3>* xzx) {
  for (size_t b = 0; b < clip.tracks.size(); ++b) {
    (*xzx)[b] = animation::SampleTrack(clip.tracks[b], t, &(*hints)[b]);
  }
}

// Paired (bench/paired_timing.h): one playback of the clip, frame by frame, with the hinted
// double SampleTrack against CompiledTrack with a cursor per track (compiled once, outside the
// loop, as the editor compiles a clip after an edit). Angle tracks give angles on both sides.
void BM_PairedPlayback(benchmark::State& state, Curve curve) {
  const animation::Clip& clip = Clip(curve);
  const std::vector<animation::CompiledTrack> compiled = Compiled(clip);
  const int frames = static_cast<int>(kDuration / kFrame) + 1;
  std::vector<Vec3> xzx(kBones);
  std::vector<Float4> values(kBones);
  bench::RunPaired(
      state, static_cast<int64_t>(frames) * kBones,
      [&] {
        std::vector<size_t> hints(kBones, 0);
        for (int f = 0; f < frames; ++f) {
          SampleHinted(clip, f * kFrame, &hints, &xzx);
          benchmark::DoNotOptimize(xzx.data());
        }
      },
      [&] { PlayCompiled(compiled, frames, &values); });
}

// Paired playback of quaternion tracks: the double rotation sampler (SampleTrackRotation: a
// quaternion, as CompiledTrack gives; it has no hint) against CompiledTrack. `euler`: the
// baseline is instead the hinted SampleTrack, which returns the rotation's angles (what playback
// of an imported clip computes today).
void BM_PairedQuaternionPlayback(benchmark::State& state, bool euler) {
  const animation::Clip& clip = QuaternionClip();
  const std::vector<animation::CompiledTrack> compiled = Compiled(clip);
  const int frames = static_cast<int>(kDuration / kFrame) + 1;
  std::vector<Quat> rotations(kBones);
  std::vector<Vec3> xzx(kBones);
  std::vector<Float4> values(kBones);
  bench::RunPaired(
      state, static_cast<int64_t>(frames) * kBones,
      [&] {
        std::vector<size_t> hints(kBones, 0);
        for (int f = 0; f < frames; ++f) {
          for (size_t b = 0; b < kBones; ++b) {
            if (euler) {
              xzx[b] = animation::SampleTrack(clip.tracks[b], f * kFrame, &hints[b]);
            } else {
              rotations[b] = animation::SampleTrackRotation(clip.tracks[b], f * kFrame);
            }
          }
          benchmark::DoNotOptimize(xzx.data());
          benchmark::DoNotOptimize(rotations.data());
        }
      },
      [&] { PlayCompiled(compiled, frames, &values); });
}

// Paired random seek: every sample at its own random time, no hint (a fresh cursor each).
void BM_PairedRandomSeek(benchmark::State& state, Curve curve) {
  const animation::Clip& clip = Clip(curve);
  const std::vector<animation::CompiledTrack> compiled = Compiled(clip);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> time(0.0, kDuration);
  std::vector<double> times(kSeekSamples);
  for (double& t : times) t = time(rng);
  std::vector<Vec3> xzx(kBones);
  std::vector<Float4> values(kBones);
  bench::RunPaired(
      state, kSeekSamples,
      [&] {
        for (int i = 0; i < kSeekSamples; ++i) {
          const size_t b = static_cast<size_t>(i % kBones);
          xzx[b] = animation::SampleTrack(clip.tracks[b], times[static_cast<size_t>(i)]);
        }
        benchmark::DoNotOptimize(xzx.data());
      },
      [&] {
        for (int i = 0; i < kSeekSamples; ++i) {
          const size_t b = static_cast<size_t>(i % kBones);
          uint32_t cursor = 0;
          values[b] = compiled[b].Sample(times[static_cast<size_t>(i)], &cursor);
        }
        benchmark::DoNotOptimize(values.data());
      });
}

// A random tree of kBones bones for the posed playback: bone i's parent a random earlier bone,
// rest transforms rigid and random (as bench/forward_kinematics_bench.cpp builds its trees).
const rig::Skeleton& Tree() {
  static const rig::Skeleton kTree = [] {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<rig::Bone> bones(kBones);
    for (int i = 0; i < kBones; ++i) {
      bones[i].name = "b" + std::to_string(i);
      bones[i].parent = i == 0 ? -1 : static_cast<int>(rng() % static_cast<unsigned>(i));
      const Vec3 axis = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
      bones[i].rest_T = Affine(Eigen::AngleAxisd(3.0 * unit(rng), axis));
      bones[i].rest_T.translation() = Vec3(unit(rng), unit(rng), unit(rng));
      bones[i].length = 0.5;
    }
    return rig::Skeleton::Create(bones, "tree").value();
  }();
  return kTree;
}

// Paired posed playback, the whole way from the clip to the bones' transforms, frame by frame:
// the hinted double SampleTrack, PoseFromEulerAngles and ForwardKinematics against CompiledTrack
// with cursors, EulerAnglesToRotationsF and ForwardKinematicsF (the float path of
// EvaluateFrameJob). Items: bones posed (frames × 64).
void BM_PairedPosedPlayback(benchmark::State& state) {
  const animation::Clip& clip = Clip(Curve::kCatmullRom);
  const rig::Skeleton& skeleton = Tree();
  const kinematics::SkeletonF skeleton_f = kinematics::SkeletonF::From(skeleton);
  const std::vector<animation::CompiledTrack> compiled = Compiled(clip);
  const int frames = static_cast<int>(kDuration / kFrame) + 1;
  std::vector<Vec3> xzx(kBones);
  std::vector<Float4> angles(kBones);
  AffineList transforms;
  AffineFList transforms_f;
  kinematics::RotationBlocksF rotations;
  bench::RunPaired(
      state, static_cast<int64_t>(frames) * kBones,
      [&] {
        std::vector<size_t> hints(kBones, 0);
        for (int f = 0; f < frames; ++f) {
          SampleHinted(clip, f * kFrame, &hints, &xzx);
          kinematics::ForwardKinematics(skeleton, kinematics::PoseFromEulerAngles(xzx),
                                        &transforms);
          benchmark::DoNotOptimize(transforms.data());
        }
      },
      [&] {
        std::vector<uint32_t> cursors(kBones, 0);
        for (int f = 0; f < frames; ++f) {
          for (size_t b = 0; b < kBones; ++b)
            angles[b] = compiled[b].Sample(f * kFrame, &cursors[b]);
          kinematics::EulerAnglesToRotationsF(angles, &rotations);
          kinematics::ForwardKinematicsF(skeleton_f, rotations, Vec3::Zero(), &transforms_f);
          benchmark::DoNotOptimize(transforms_f.data());
        }
      });
}

BENCHMARK(BM_PairedPosedPlayback);
BENCHMARK_CAPTURE(BM_PairedPlayback, catmull_rom, Curve::kCatmullRom);
BENCHMARK_CAPTURE(BM_PairedPlayback, bezier_auto_clamped, Curve::kBezierAutoClamped);
BENCHMARK_CAPTURE(BM_PairedPlayback, bezier_free, Curve::kBezierFree);
BENCHMARK_CAPTURE(BM_PairedQuaternionPlayback, rotation, false);
BENCHMARK_CAPTURE(BM_PairedQuaternionPlayback, euler, true);
BENCHMARK_CAPTURE(BM_PairedRandomSeek, catmull_rom, Curve::kCatmullRom);
BENCHMARK_CAPTURE(BM_PairedRandomSeek, bezier_auto_clamped, Curve::kBezierAutoClamped);
BENCHMARK_CAPTURE(BM_SamplePlayback, catmull_rom, Curve::kCatmullRom);
BENCHMARK_CAPTURE(BM_SamplePlayback, bezier_auto_clamped, Curve::kBezierAutoClamped);
BENCHMARK_CAPTURE(BM_SamplePlayback, bezier_free, Curve::kBezierFree);
BENCHMARK_CAPTURE(BM_SampleRandomSeek, catmull_rom, Curve::kCatmullRom);
BENCHMARK_CAPTURE(BM_SampleRandomSeek, bezier_auto_clamped, Curve::kBezierAutoClamped);
BENCHMARK_CAPTURE(BM_SampleRandomSeek, bezier_free, Curve::kBezierFree);

}  // namespace
}  // namespace marionette

BENCHMARK_MAIN();
