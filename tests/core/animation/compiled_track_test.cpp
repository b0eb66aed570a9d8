#include "core/animation/compiled_track.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/animation/sample_track.h"
#include "core/edit/open_rig_file.h"
#include "tests/support/test_data.h"

namespace marionette::animation {
namespace {

// An angle track of `count` keys at uneven times in [0, 3] with angles in [-170, 170], every
// segment interpolated as `how` (kBezier with free handles off the thirds when `free`).
Track AngleTrack(Interpolation how, bool free, unsigned seed, int count = 12) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> degrees(-170, 170), gap(0.1, 0.5), unit(0, 1);
  Track track;
  double t = 0;
  for (int k = 0; k < count; ++k) {
    Key key;
    key.time = t;
    key.xzx = Vec3(degrees(rng), degrees(rng), degrees(rng));
    key.interpolation = how;
    if (free) {
      for (ChannelHandles& h : key.handles) {
        h.in_type = h.out_type = HandleType::kFree;
        h.in = {-0.05 * unit(rng), 40 * unit(rng)};
        h.out = {0.05 * unit(rng), -40 * unit(rng)};
      }
    }
    track.keys.push_back(key);
    t += gap(rng);
  }
  return track;
}

// The largest |difference| over channels and samples: 2000 random times in and around the keys,
// every key time and the midpoints, each sampled through one cursor in random order.
double WorstAngleError(const Track& track) {
  const CompiledTrack compiled(track);
  std::mt19937 rng(3);
  const double t0 = track.keys.front().time, t1 = track.keys.back().time;
  std::uniform_real_distribution<double> time(t0 - 0.5, t1 + 0.5);
  std::vector<double> times;
  for (int i = 0; i < 2000; ++i) times.push_back(time(rng));
  for (size_t k = 0; k < track.keys.size(); ++k) {
    times.push_back(track.keys[k].time);
    if (k + 1 < track.keys.size())
      times.push_back((track.keys[k].time + track.keys[k + 1].time) / 2);
  }
  uint32_t cursor = 0;
  double worst = 0;
  for (double t : times) {
    const Float4 v = compiled.Sample(t, &cursor);
    const Vec3 reference = SampleTrack(track, t);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(v[c] - reference[c]));
  }
  return worst;
}

// The contract's bound: 1e-6 × (1° + the largest |key angle|).
double AngleBound(const Track& track) {
  double largest = 0;
  for (const Key& k : track.keys) largest = std::max(largest, k.xzx.cwiseAbs().maxCoeff());
  return 1e-6 * (1 + largest);
}

TEST(CompiledTrack, EveryAngleInterpolationIsWithinTheContract) {
  struct Case {
    const char* name;
    Interpolation how;
    bool free;
  };
  for (const Case& c :
       {Case{"catmull-rom", Interpolation::kCatmullRom, false},
        Case{"linear", Interpolation::kLinear, false}, Case{"step", Interpolation::kStep, false},
        Case{"bezier auto-clamped", Interpolation::kBezier, false},
        Case{"bezier free", Interpolation::kBezier, true}}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Track track = AngleTrack(c.how, c.free, seed);
      EXPECT_LE(WorstAngleError(track), AngleBound(track)) << c.name << ", seed " << seed;
    }
  }
}

// Mixed interpolations in one track, a single key and no key.
TEST(CompiledTrack, MixedSingleAndEmptyTracksSampleAsTheReference) {
  Track mixed = AngleTrack(Interpolation::kCatmullRom, false, 9, 20);
  const Interpolation cycle[] = {Interpolation::kLinear, Interpolation::kStep,
                                 Interpolation::kBezier, Interpolation::kCatmullRom};
  for (size_t k = 0; k < mixed.keys.size(); ++k) mixed.keys[k].interpolation = cycle[k % 4];
  EXPECT_LE(WorstAngleError(mixed), AngleBound(mixed));
  const Track single = AngleTrack(Interpolation::kCatmullRom, false, 2, 1);
  uint32_t cursor = 0;
  const Float4 v = CompiledTrack(single).Sample(5.0, &cursor);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(v[c], static_cast<float>(single.keys[0].xzx[c]));
  const Float4 none = CompiledTrack(Track{}).Sample(1.0, &cursor);
  EXPECT_EQ(none[0], 0.0f);
  EXPECT_EQ(none[2], 0.0f);
}

// A quaternion track: unit keys about random axes, consecutive keys up to 170° apart and some in
// opposite hemispheres, one pair nearly equal; interpolated as `how` (cubic splines with random
// tangents).
Track QuaternionTrack(Interpolation how, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1), gap(0.1, 0.5);
  Track track;
  track.quaternion = true;
  Quat q = Quat::Identity();
  double t = 0;
  for (int k = 0; k < 12; ++k) {
    const double angle = k == 5 ? 1e-5 : 3 * std::abs(unit(rng));
    q = q * Quat(Eigen::AngleAxisd(angle, Vec3(unit(rng), unit(rng), unit(rng)).normalized()));
    Key key;
    key.time = t;
    const double sign = k % 3 == 0 ? -1 : 1;
    key.rotation = Vec4(sign * q.x(), sign * q.y(), sign * q.z(), sign * q.w());
    key.interpolation = how;
    key.in_tangent = Vec4(unit(rng), unit(rng), unit(rng), unit(rng));
    key.out_tangent = Vec4(unit(rng), unit(rng), unit(rng), unit(rng));
    track.keys.push_back(key);
    t += gap(rng);
  }
  return track;
}

TEST(CompiledTrack, QuaternionTracksAreWithinTheContract) {
  for (Interpolation how : {Interpolation::kLinear, Interpolation::kStep,
                            Interpolation::kCubicSpline, Interpolation::kCatmullRom}) {
    const Track track = QuaternionTrack(how, 4);
    const CompiledTrack compiled(track);
    uint32_t cursor = 0;
    double worst = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double t = -0.2 + i * (track.keys.back().time + 0.4) / 4000;
      const Float4 v = compiled.Sample(t, &cursor);
      const Quat r = SampleTrackRotation(track, t);
      const Vec4 reference(r.x(), r.y(), r.z(), r.w());
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(v[c] - reference[c]));
    }
    EXPECT_LE(worst, 1e-6) << InterpolationName(how);
  }
}

// The cursor changes nothing but the time to find the segment: the same samples, bit for bit, in
// forward, backward and random order as with a fresh cursor each time.
TEST(CompiledTrack, TheCursorGivesTheSameSamplesInAnyOrder) {
  const Track track = AngleTrack(Interpolation::kCatmullRom, false, 6, 30);
  const CompiledTrack compiled(track);
  std::vector<double> times;
  for (int i = 0; i < 600; ++i) times.push_back(i / 60.0);
  std::vector<double> order = times;
  std::reverse(order.begin(), order.end());
  order.insert(order.end(), times.begin(), times.end());
  std::shuffle(order.begin(), order.end(), std::mt19937(1));
  uint32_t cursor = 0;
  for (double t : order) {
    uint32_t fresh = 0;
    const Float4 a = compiled.Sample(t, &cursor), b = compiled.Sample(t, &fresh);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c], b[c]) << t;
  }
}

// Fox's clips (quaternion tracks imported from glTF): every track within the contract.
TEST(CompiledTrack, TheFoxClipsAreWithinTheContract) {
  const std::string path = "gltf/Fox/Fox.glb";
  MARIONETTE_REQUIRE_SHARED_DATA(path);
  Result<io::RigFile> file = edit::OpenRigFile(testing::SharedDataPath(path));
  ASSERT_TRUE(file.ok()) << file.error().message;
  double worst = 0;
  for (const Track& track : file->clip.tracks) {
    if (!track.quaternion || track.keys.empty()) continue;
    const CompiledTrack compiled(track);
    uint32_t cursor = 0;
    for (int i = 0; i <= 1000; ++i) {
      const double t = i * track.keys.back().time / 1000;
      const Float4 v = compiled.Sample(t, &cursor);
      const Quat r = SampleTrackRotation(track, t);
      const Vec4 reference(r.x(), r.y(), r.z(), r.w());
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(v[c] - reference[c]));
    }
  }
  std::printf("Fox: largest quaternion component error %.3g\n", worst);
  EXPECT_LE(worst, 1e-6);
}

}  // namespace
}  // namespace marionette::animation
