// Where Bézier handles are: computed types from the neighbouring keys, stored ones as stored,
// and the curves they make when sampled (vector = straight, auto = Catmull-Rom, auto-clamped =
// no overshoot).
#include "core/animation/key_handles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/animation/sample_track.h"

namespace marionette::animation {
namespace {

Key BezierKey(double time, const Vec3& xzx) {
  Key key{time, xzx, Interpolation::kBezier};
  return key;
}

void SetAllSides(Track* track, HandleType type) {
  for (Key& key : track->keys) {
    for (ChannelHandles& handles : key.handles) handles.in_type = handles.out_type = type;
  }
}

// Keys (0, 0), (1, 6), (3, 9), (4, 0) on θ1: the middle keys' auto-clamped slopes by hand.
// Key 1: before 6/1, after 3/2, through (9-0)/3 = 3, limit 3·min(6, 1.5) = 4.5: slope 3.
// Key 2: before 1.5, after -9: an extremum, slope 0. The ends are flat.
TEST(KeyHandles, AutoClampedOffsetsByHand) {
  Track track{0,
              {BezierKey(0, {0, 0, 0}), BezierKey(1, {6, 0, 0}), BezierKey(3, {9, 0, 0}),
               BezierKey(4, {0, 0, 0})}};
  const HandleOffset in1 = EffectiveHandle(track.keys, 1, 0, HandleSide::kIn);
  const HandleOffset out1 = EffectiveHandle(track.keys, 1, 0, HandleSide::kOut);
  EXPECT_DOUBLE_EQ(in1.dt, -1.0 / 3);
  EXPECT_DOUBLE_EQ(in1.dv, -1.0);
  EXPECT_DOUBLE_EQ(out1.dt, 2.0 / 3);
  EXPECT_DOUBLE_EQ(out1.dv, 2.0);
  const HandleOffset out2 = EffectiveHandle(track.keys, 2, 0, HandleSide::kOut);
  EXPECT_DOUBLE_EQ(out2.dt, 1.0 / 3);
  EXPECT_DOUBLE_EQ(out2.dv, 0.0);
  const HandleOffset in0 = EffectiveHandle(track.keys, 0, 0, HandleSide::kIn);
  EXPECT_DOUBLE_EQ(in0.dt, -1.0 / 3);  // the end key borrows its only segment's length
  EXPECT_DOUBLE_EQ(in0.dv, 0.0);
}

TEST(KeyHandles, VectorHandlesGiveAStraightLine) {
  Track track{0, {BezierKey(0.5, {10, -20, 3}), BezierKey(2, {40, 10, -3})}};
  SetAllSides(&track, HandleType::kVector);
  const HandlePoints points = KeyHandlePoints(track.keys, 0, 1);
  EXPECT_DOUBLE_EQ(points.out.time, 1.0);
  EXPECT_DOUBLE_EQ(points.out.value, -10.0);
  for (int i = 0; i <= 30; ++i) {
    const double t = 0.5 + 1.5 * i / 30;
    const double s = (t - 0.5) / 1.5;
    const Vec3 expected = Vec3(10, -20, 3) + s * Vec3(30, 30, -6);
    EXPECT_TRUE(SampleTrack(track, t).isApprox(expected, 1e-12)) << t;
  }
}

// Auto sides are the Catmull-Rom tangents a third of a segment long: the Bézier track samples
// exactly as the Catmull-Rom one, on uneven key times.
TEST(KeyHandles, AutoHandlesReproduceCatmullRom) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-180, 180), gap(0.05, 2);
  Track bezier{0, {}}, catmull_rom{0, {}};
  double t = 0;
  for (int k = 0; k < 7; ++k) {
    const Vec3 xzx(angle(random), angle(random), angle(random));
    bezier.keys.push_back(BezierKey(t, xzx));
    catmull_rom.keys.push_back(Key{t, xzx, Interpolation::kCatmullRom});
    t += gap(random);
  }
  SetAllSides(&bezier, HandleType::kAuto);
  const double end = bezier.keys.back().time;
  for (int i = 0; i <= 700; ++i) {
    const double at = end * i / 700;
    ASSERT_TRUE(SampleTrack(bezier, at).isApprox(SampleTrack(catmull_rom, at), 1e-10)) << at;
  }
}

// Track-level property: auto-clamped curves stay within the values of each segment's keys.
TEST(KeyHandles, AutoClampedTracksNeverOvershoot) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> angle(-90, 90), gap(0.01, 1);
  for (int set = 0; set < 1000; ++set) {
    Track track{0, {}};
    double t = 0;
    for (int k = 0; k < 6; ++k, t += gap(random)) {
      track.keys.push_back(BezierKey(t, {angle(random), angle(random), angle(random)}));
    }
    for (size_t k = 0; k + 1 < track.keys.size(); ++k) {
      const Key &a = track.keys[k], &b = track.keys[k + 1];
      for (int i = 1; i < 16; ++i) {
        const Vec3 v = SampleTrack(track, a.time + (b.time - a.time) * i / 16);
        for (int c = 0; c < 3; ++c) {
          ASSERT_GE(v[c], std::min(a.xzx[c], b.xzx[c]) - 1e-9) << set;
          ASSERT_LE(v[c], std::max(a.xzx[c], b.xzx[c]) + 1e-9) << set;
        }
      }
    }
  }
}

TEST(KeyHandles, FreeSidesUseTheirStoredOffsets) {
  Track track{0, {BezierKey(0, {0, 0, 0}), BezierKey(1, {10, 0, 0})}};
  track.keys[0].handles[0].out_type = HandleType::kFree;
  track.keys[0].handles[0].out = {0.5, 0};
  track.keys[1].handles[0].in_type = HandleType::kFree;
  track.keys[1].handles[0].in = {-0.5, 0};
  // By hand: s = 1/2 at t = 1/2 (symmetry): 10·(3·(1/2)(1/4) + 1/8) = 5; at s = 1/4 the time is
  // 1.5·(1/4)(3/4) + 1/64 = 0.296875 and the value 10·(3·(3/4)(1/16) + 1/64) = 1.5625.
  EXPECT_NEAR(SampleTrack(track, 0.5)[0], 5.0, 1e-12);
  EXPECT_NEAR(SampleTrack(track, 0.296875)[0], 1.5625, 1e-12);
}

// An aligned side facing a free one points opposite it and keeps its own time extent.
TEST(KeyHandles, AnAlignedSideOpposesItsTwin) {
  Track track{0, {BezierKey(0, {0, 0, 0}), BezierKey(1, {5, 0, 0}), BezierKey(2, {0, 0, 0})}};
  ChannelHandles& handles = track.keys[1].handles[0];
  handles.out_type = HandleType::kFree;
  handles.out = {0.25, 1.0};
  handles.in_type = HandleType::kAligned;
  handles.in = {-0.5, 7.0};  // only its time extent counts
  const HandleOffset in = EffectiveHandle(track.keys, 1, 0, HandleSide::kIn);
  EXPECT_DOUBLE_EQ(in.dt, -0.5);
  EXPECT_DOUBLE_EQ(in.dv, -2.0);
}

TEST(KeyHandles, ASingleKeyHasNoHandleLength) {
  Track track{0, {BezierKey(1, {3, 4, 5})}};
  const HandlePoints points = KeyHandlePoints(track.keys, 0, 2);
  EXPECT_DOUBLE_EQ(points.in.time, 1.0);
  EXPECT_DOUBLE_EQ(points.out.value, 5.0);
  EXPECT_EQ(SampleTrack(track, 7), Vec3(3, 4, 5));
}

}  // namespace
}  // namespace marionette::animation
